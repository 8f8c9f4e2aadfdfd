// The example configs of sweeps/examples do what their comments say (those cheap enough to
// run here; the others are run by the slow tests and scripts/reproduce.sh).
#include "sweeps/config/config_toml.hpp"
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

TEST_CASE("intersecting slopes: the train climbs into a flank and is turned round and the flanks keep it in the channel", "[sweeps][examples][ramp]") {
    // What the example claims, not one trajectory: which flank the train meets next and where
    // it turns depend on its snaking state, which a 1e-4 change of the joints' softness moves.
    const snake::SweepConfig c = snake::load_config(SNAKESWEEP_SOURCE_DIR "/sweeps/examples/intersecting_slopes.toml");
    REQUIRE(c.run_count() == 1);
    snake::SimSpec s = c.run_spec(0);
    REQUIRE(s.arena.ramps.size() == 3);
    s.numerics.duration = 50;
    s.numerics.transient = 0;
    const auto r = snake::simulate(s);
    REQUIRE(r.status == snake::RunStatus::ok);
    std::size_t top = 0;  // the sample where the head is furthest up the main slope
    double max_abs_y = 0;
    int reversals = 0, dir = 0;  // turns along the channel: x runs 3 m back from its last extreme
    double extreme = 0;
    for (std::size_t i = 0; i < r.samples(); ++i) {
        const double x = r.head_pose[4 * i], y = r.head_pose[4 * i + 1];
        if (x > r.head_pose[4 * top]) top = i;
        max_abs_y = std::max(max_abs_y, std::abs(y));
        if (dir >= 0 && x > extreme) extreme = x, dir = 1;
        else if (dir <= 0 && x < extreme) extreme = x, dir = -1;
        else if (std::abs(x - extreme) > 3.0) ++reversals, dir = -dir, extreme = x;
    }
    const double x_top = r.head_pose[4 * top], x_end = r.head_pose[4 * (r.samples() - 1)];
    INFO("head furthest up at x = " << x_top << " (t = " << r.t[top] << " s), |y| up to " << max_abs_y
                                    << ", at the end x = " << x_end << ", " << reversals << " reversals along the channel");
    CHECK(x_top > 6.0);          // it climbed the 2 % slope (foot at x = 1)
    CHECK(max_abs_y > 2.0);      // onto a flank (foot lines at y = +-2)
    CHECK(max_abs_y < 4.0);      // never over one (30 %: 0.6 m up at |y| = 4)
    CHECK(reversals >= 2);       // turned round (back down the slope) and turned again: up and down the channel
}

TEST_CASE("the demo, a newcomer's first sweep, runs at the defaults and does not warn about itself", "[sweeps][examples]") {
    const snake::SweepConfig c = snake::load_config(SNAKESWEEP_SOURCE_DIR "/sweeps/examples/demo.toml");
    INFO((c.warnings.empty() ? std::string() : c.warnings[0]));
    CHECK(c.warnings.empty());
    CHECK(c.run_count() == 12);
    const snake::SimSpec defaults;
    CHECK(c.run_spec(0).numerics.dt == defaults.numerics.dt);
    CHECK(c.run_spec(0).numerics.duration - c.run_spec(0).numerics.transient >= 50);
}

TEST_CASE("the ensemble example runs every (k, a) cell from 8 starts and does not warn about itself", "[sweeps][examples]") {
    const snake::SweepConfig c = snake::load_config(SNAKESWEEP_SOURCE_DIR "/sweeps/examples/ensemble_ka.toml");
    INFO((c.warnings.empty() ? std::string() : c.warnings[0]));
    CHECK(c.warnings.empty());
    CHECK(c.swept() == std::vector<std::string>{"a", "k", "seed"});
    CHECK(c.run_count() == 3 * 5 * 8);
    // the members of a cell differ in their seed only: the last axis varies fastest
    for (std::size_t i = 1; i < 8; ++i) {
        CHECK(c.run_spec(i).seed == i);
        CHECK(c.run_spec(i).car.k == c.run_spec(0).car.k);
    }
}
