// classify/lyapunov.hpp: the divergence curve's range below saturation, and when it resolves
// an exponent (from the nearest neighbours ten times closer than unrelated points).
#include "classify/lyapunov.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "classify/classify.hpp"
#include "classify/reference_series.hpp"

using namespace snake::cls;

TEST_CASE("the range is how far below saturation the divergence curve starts, and Lorenz x resolves its exponent", "[classify]") {
    const LyapunovResult r = largest_lyapunov(reference::lorenz(5000, 0.01), 0.01);
    INFO("range " << r.range << ", exponent " << r.exponent << ", m " << r.dimension);
    REQUIRE(r.ok);
    CHECK(r.range == r.rosenstein.random_level - r.rosenstein.mean_log.front());
    CHECK(r.range > std::log(10.0));  // a 2-dimensional attractor: neighbours ~50 times closer
    CHECK(r.resolved());
    CHECK(unresolved_reason(r).empty());
}

TEST_CASE("points that fill a 10-dimensional space have no close neighbours: no exponent is resolved", "[classify]") {
    LyapunovOptions opt;
    opt.lag = 1;
    opt.dimension = 10;
    const LyapunovResult r = largest_lyapunov(reference::white(3000), 1, opt);
    INFO("range " << r.range << ", slope " << r.exponent);
    REQUIRE(r.ok);
    CHECK(r.range < 1.0);  // the nearest neighbour of 3000 points in 10 dimensions is not close
    CHECK_FALSE(r.resolved());
    CHECK_THAT(unresolved_reason(r), Catch::Contains("not resolved") && Catch::Contains("times closer"));
}

TEST_CASE("an exponent is resolved from a factor of ten between the nearest neighbours and unrelated points", "[classify]") {
    LyapunovResult r;
    r.ok = true;
    r.range = std::log(10.0) * (1 - 1e-12);
    CHECK_FALSE(r.resolved());
    CHECK_THAT(unresolved_reason(r), Catch::Contains("only 10 times closer"));
    r.range = std::log(10.0);
    CHECK(r.resolved());
    r.ok = false;  // no curve at all
    r.note = "too few points for the embedding";
    CHECK_FALSE(r.resolved());
    CHECK(unresolved_reason(r) == "not resolved: too few points for the embedding");
}

TEST_CASE("a chaotic label shows no exponent from an unresolved divergence, and the model's regardless", "[classify]") {
    Evidence e;
    e.label = "chaotic";
    e.exponent_method = "divergence";
    e.lyapunov.ok = true;
    e.lyapunov.range = 1.5;  // a factor 4.5
    CHECK_THAT(lyapunov_not_applicable(e), Catch::Contains("only 4.48 times closer") && Catch::Contains("observe more coordinates"));
    e.lyapunov.range = 3.0;
    CHECK(lyapunov_not_applicable(e).empty());
    e.lyapunov.range = 1.5;
    e.exponent_method = "model";  // the model needs no close neighbours
    CHECK(lyapunov_not_applicable(e).empty());
    CHECK(exponent_unresolved("model", e.lyapunov).empty());
}
