// Adiabatic continuation: the ramp's values there and back, the state carried from value to
// value (the same as one simulation changed by hand), the same result on any number of threads.
#include "sweeps/studies/continuation.hpp"

#include "engine/parameters.hpp"
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace snake;

namespace {
SimSpec one_car(double k) {
    SimSpec s;
    find_parameter("cars")->set(s, 1);
    find_parameter("a")->set(s, 1);
    find_parameter("k")->set(s, k);
    return s;
}
ContinuationSpec quick() {
    ContinuationSpec c;
    c.parameter = "slope";
    c.start = 0;
    c.stop = 0.04;
    c.step = 0.02;
    c.warmup = 20;
    c.settle = 10;
    c.window = 5;
    return c;
}
}  // namespace

TEST_CASE("a continuation goes out and back through its values", "[continuation]") {
    const auto v = continuation_values(quick());
    REQUIRE(v.size() == 5);
    CHECK(v[0] == std::pair<double, int>{0.0, 0});
    CHECK(v[2] == std::pair<double, int>{0.04, 0});
    CHECK(v[4] == std::pair<double, int>{0.0, 1});
    ContinuationSpec down = quick();
    down.start = 0.04;
    down.stop = 0;
    down.there_and_back = false;
    CHECK(continuation_values(down).size() == 3);
    CHECK(continuation_values(down).back().first == Approx(0).margin(1e-12));
}

TEST_CASE("the state is carried from value to value and the result does not depend on threads", "[continuation]") {
    const ContinuationSpec c = quick();
    const auto one = run_continuations({one_car(2), one_car(1)}, c, 1);
    const auto two = run_continuations({one_car(2), one_car(1)}, c, 2);
    REQUIRE(one.size() == 2);
    REQUIRE(one[0].size() == 5);
    for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = 0; j < 5; ++j) {
            CHECK(one[i][j].v_slope == two[i][j].v_slope);
            CHECK(one[i][j].mean_abs_omega == two[i][j].mean_abs_omega);
        }
    // the same as one simulation whose slope is changed by hand at the same steps
    SimSpec s = one_car(2);
    Simulation sim(s);
    sim.advance(20);
    sim.set_slope(0.02);
    sim.advance(10);
    CHECK(one[0][1].time == Approx(sim.time()));
    double pos[3], vel[3];
    sim.centre_of_mass(pos, vel);
    CHECK(one[0][1].v_slope == Approx(vel[0]).epsilon(0.1));  // the window's mean against the end value
    // climbing costs speed: slower at 4 % than on the flat, both ways
    CHECK(one[0][2].v_slope < one[0][0].v_slope);
    CHECK(one[0][2].v_slope < one[0][4].v_slope);
    CHECK(one[0][0].v_slope > 0);
}

TEST_CASE("a continuation refuses what a running train cannot change and bad ranges", "[continuation]") {
    ContinuationSpec c = quick();
    c.parameter = "cars";
    CHECK_THROWS_WITH(run_continuations({one_car(1)}, c), Catch::Contains("expected \"slope\", \"k\" or \"a\""));
    c = quick();
    c.step = 0;
    CHECK_THROWS_AS(run_continuations({one_car(1)}, c), InvalidSpec);
    c = quick();
    c.stop = 5;  // beyond the slope's range
    CHECK_THROWS_WITH(run_continuations({one_car(1)}, c), Catch::Contains("slope"));
    // a warm-up of 1e300 s was finite, overflowed the step count and was skipped without a word
    c = quick();
    c.warmup = 1e300;
    CHECK_THROWS_WITH(run_continuations({one_car(1)}, c), Catch::Contains("warmup") && Catch::Contains("<= 1e7"));
    // and a running simulation refuses such a span itself
    Simulation sim(one_car(1));
    CHECK_THROWS_AS(sim.advance(1e300), InvalidSpec);
    CHECK(sim.time() == 0);
    // nor a drive outside the parameter table (a continuation's values are checked the same way)
    CHECK_THROWS_WITH(sim.set_drive(std::nan(""), 1), Catch::Contains("set_drive: k"));
    CHECK_THROWS_WITH(sim.set_drive(1, -1), Catch::Contains("set_drive: a"));
}

TEST_CASE("5 cars with k = 0.2 cannot climb a 5 % grade and with k = 1.2 climb 2 % and are turned round at 4 %", "[continuation][slow]") {
    // docs/continuation.md: the paper's velocity profile (a = 1).
    auto five = [](double k) {
        SimSpec s;
        find_parameter("cars")->set(s, 5);
        find_parameter("a")->set(s, 1);
        find_parameter("k")->set(s, k);
        return s;
    };
    ContinuationSpec at5;
    at5.start = at5.stop = 0.05;
    at5.there_and_back = false;
    const auto weak = run_continuations({five(0.2)}, at5);
    CHECK(weak[0][0].v_slope < 0);  // pushed downhill
    ContinuationSpec ramp;
    ramp.start = 0;
    ramp.stop = 0.04;
    ramp.step = 0.02;
    ramp.there_and_back = false;
    const auto strong = run_continuations({five(1.2)}, ramp);
    REQUIRE(strong[0].size() == 3);
    CHECK(strong[0][0].v_slope > 0.5);
    CHECK(strong[0][1].v_slope > 0.5);  // climbs 2 %
    CHECK(strong[0][2].v_slope < 0);    // turned round at 4 % (a step of 0.02 here, 0.01 in the figure)
}
