// Arenas: a wall stops the train, a box is pushed, a slope's grade and heading.
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::SimSpec;

namespace {
SimSpec straight_train() {
    SimSpec s;
    s.cars = 5;
    s.controller.a = 1;
    s.car.k = 1;  // snaking at about 32 rad/s (docs/fidelity.md)
    s.numerics.duration = 8;
    return s;
}
}  // namespace

TEST_CASE("a wall across the path stops the train: nothing passes it", "[engine][arena]") {
    SimSpec s = straight_train();
    snake::WallSpec w;
    w.x = 1.5;
    w.length = 6;
    w.angle = M_PI / 2;  // across the +x direction of travel
    s.arena.walls.push_back(w);
    const auto r = snake::simulate(s);
    REQUIRE(r.status == snake::RunStatus::ok);
    const double face = w.x - w.thickness / 2;
    double max_head = -1e9;
    for (std::size_t i = 0; i < r.samples(); ++i) max_head = std::max(max_head, r.head_pose[4 * i]);
    INFO("head reached x = " << max_head << ", wall face at " << face);
    CHECK(max_head > face - 0.3);           // it got to the wall
    // and its body (radius 0.08) did not pass it: the soft contact (2000 N/m a point, as in
    // the original) gives way by a few cm on impact and the train comes to rest against it
    CHECK(max_head < face - 0.08 + 0.06);
    CHECK(r.head_pose[4 * (r.samples() - 1)] < face - 0.08 + 0.03);
    // without the wall it runs on
    SimSpec free = straight_train();
    const auto f = snake::simulate(free);
    CHECK(f.head_pose[4 * (f.samples() - 1)] > 3.0);
}

TEST_CASE("a movable box in the path is pushed", "[engine][arena]") {
    SimSpec s = straight_train();
    snake::BoxSpec b;
    b.x = 1.0;
    s.arena.boxes.push_back(b);
    snake::Simulation sim(s);
    double start[3], end[3];
    sim.box_position(0, start);
    sim.advance(6.0);
    sim.box_position(0, end);
    INFO("box moved from x = " << start[0] << " to " << end[0]);
    CHECK(sim.status() == snake::RunStatus::ok);
    CHECK(std::hypot(end[0] - start[0], end[1] - start[1]) > 0.3);
    CHECK(end[2] == Approx(b.size_z / 2).margin(0.01));  // still on the ground
}

TEST_CASE("heading pi on a slope faces the train downhill", "[engine][arena]") {
    SimSpec s;
    s.cars = 3;
    s.car.k = 0;
    s.controller.wheel_friction = 0;
    s.arena.slope = 0.1;
    s.arena.heading = M_PI;
    s.numerics.duration = 1.0;
    const auto r = snake::simulate(s);
    // rolling down the slope (-x) is rolling forward for a train facing downhill
    CHECK(r.v_slope.back() < -0.5);
    CHECK(r.omega.back() > 10);
    CHECK(std::fabs(r.head_pose[4 * (r.samples() - 1) + 3]) == Approx(M_PI).margin(0.01));
}
