// The cross-distance test (Wernecke, Sandor, Gros 2017) on reference systems: Lorenz and
// Henon strongly chaotic, a limit cycle regular.
#include "classify/model_tests/cross_distance.hpp"
#include "classify/model_tests/reference_flows.hpp"

#include <catch2/catch.hpp>

#include <cmath>

TEST_CASE("Lorenz is strongly chaotic: nu near 0 and C near 0", "[classify][cross_distance]") {
    auto lorenz = snake::lorenz_twin();
    snake::CrossDistanceOptions o;
    o.transient = 50;
    o.spacing = 3;
    o.horizon = snake::horizon_for(0.906, 1e-9, 5, 100);
    const auto r = snake::cross_distance_test(*lorenz, o);
    INFO("nu " << r.nu << " C " << r.correlation << " horizon " << r.horizon);
    CHECK(r.horizon == Approx(2 * std::log(1e9) / 0.906));
    CHECK(r.pairs == 24);
    CHECK(std::fabs(r.nu) < 0.2);
    CHECK(std::fabs(r.correlation) < 0.4);
    CHECK(r.label == "strongly_chaotic");
    CHECK(r.distance.size() == 5);
}

TEST_CASE("Henon is strongly chaotic", "[classify][cross_distance]") {
    auto henon = snake::henon_twin();
    snake::CrossDistanceOptions o;
    o.transient = 100;
    o.spacing = 7;
    o.horizon = snake::horizon_for(0.419, 1e-9, 5, 200);
    const auto r = snake::cross_distance_test(*henon, o);
    INFO("nu " << r.nu << " C " << r.correlation);
    CHECK(std::fabs(r.nu) < 0.2);
    CHECK(r.label == "strongly_chaotic");
}

TEST_CASE("a limit cycle is regular: nu near 1 and C near 1", "[classify][cross_distance]") {
    auto cycle = snake::limit_cycle_twin();
    snake::CrossDistanceOptions o;
    o.transient = 20;
    o.spacing = 1.3;
    o.horizon = snake::horizon_for(0.0, 1e-9, 5, 40);
    const auto r = snake::cross_distance_test(*cycle, o);
    INFO("nu " << r.nu << " C " << r.correlation);
    CHECK(r.horizon == 40);
    CHECK(r.nu == Approx(1.0).margin(0.1));
    CHECK(r.correlation > 0.99);
    CHECK(r.label == "regular");
    // the cost: 24 pairs of 5 twins and the reference, each over the horizon, plus spacing
    CHECK(r.simulated == Approx(24 * 6 * 40 + 23 * 1.3));
}

TEST_CASE("a test without two deltas or with a zero horizon is refused", "[classify][cross_distance]") {
    auto cycle = snake::limit_cycle_twin();
    snake::CrossDistanceOptions o;
    o.deltas = {1e-6};
    CHECK(snake::cross_distance_test(*cycle, o).note.find("two deltas") != std::string::npos);
    o.deltas = {1e-6, 1e-5};
    o.horizon = 0;
    CHECK_FALSE(snake::cross_distance_test(*cycle, o).healthy);
}
