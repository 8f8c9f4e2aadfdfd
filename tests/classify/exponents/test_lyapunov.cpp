// classify/exponents/lyapunov.hpp: the divergence curve's range below saturation, and when it resolves
// an exponent (from the nearest neighbours ten times closer than unrelated points).
#include "classify/exponents/lyapunov.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "classify/labels/classify.hpp"
#include "classify/testing/reference_series.hpp"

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

TEST_CASE("check_dimension recomputes the slope with two delays more, the same lag and Theiler window, 2000 references", "[classify]") {
    const std::vector<double> x = reference::lorenz(5000, 0.01);
    LyapunovResult r = largest_lyapunov(x, 0.01);
    REQUIRE(r.ok);
    check_dimension(r, x, 0.01);
    LyapunovOptions opt;
    opt.lag = r.lag;
    opt.dimension = r.dimension + 2;
    opt.theiler = r.theiler;
    opt.max_references = 2000;
    CHECK(r.check_dimension == r.dimension + 2);
    CHECK(r.check_exponent == largest_lyapunov(x, 0.01, opt).exponent);
    CHECK(r.check_exponent == Approx(r.exponent).epsilon(0.1));  // Lorenz: 1.19 and 1.15
    CHECK(r.resolved());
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
    // a slope that depends on the embedding is not resolved either, however wide the range
    r.range = 5;
    r.exponent = 1.0;
    r.dimension = 4;
    r.check_dimension = 6;
    r.check_exponent = 1.19;
    CHECK(r.resolved());
    r.check_exponent = 0.79;
    CHECK_FALSE(r.resolved());
    CHECK_THAT(unresolved_reason(r), Catch::Contains("the slope depends on the embedding (1 per time unit with 4 coordinates, 0.79 with 6)"));
    r.check_exponent = std::nan("");  // not checked
    CHECK(r.resolved());
    r.ok = false;  // no curve at all
    r.note = "too few points for the embedding";
    CHECK_FALSE(r.resolved());
    CHECK(unresolved_reason(r) == "not resolved: too few points for the embedding");
}

TEST_CASE("a chaotic label shows no exponent from an unresolved divergence, and the model's regardless", "[classify]") {
    Evidence e;
    e.label = Label::chaotic;
    e.rule = snake::cls::Rule::chaotic;
    e.exponent_method = snake::cls::ExponentMethod::divergence;
    e.mean_periods = 100;
    e.lyapunov.ok = true;
    e.lyapunov.range = 1.5;  // a factor 4.5
    CHECK_THAT(lyapunov_not_applicable(e), Catch::Contains("only 4.48 times closer") && Catch::Contains("observe more coordinates"));
    e.lyapunov.range = 3.0;
    CHECK(lyapunov_not_applicable(e).empty());
    e.lyapunov.range = 1.5;
    e.exponent_method = snake::cls::ExponentMethod::model;  // the model needs no close neighbours
    CHECK(lyapunov_not_applicable(e).empty());
    CHECK(exponent_unresolved(snake::cls::exponent_choice(e), e.lyapunov).empty());
}
