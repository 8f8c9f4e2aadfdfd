// Arenas: a wall stops the train, walls reverse it as in the original, a box is pushed, a slope's grade and heading, ramps climbed or turning the train.
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::SimSpec;

namespace {
SimSpec straight_train() {
    SimSpec s;
    s.cars = 5;
    s.controller.a = 1;
    s.car.k = 1;  // snaking at about 31 rad/s (docs/validation/fidelity.md)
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

TEST_CASE("walls reverse the train as in the original: ahead and back and ahead again", "[engine][arena]") {
    // The original's "wall" scene (fkubandt/wheeled_snake_robots, env = 1 of the replica in
    // ../shared/oracle) in the train's frame: a 10 x 0.3 x 1.5 m wall whose face is 4.296 m
    // ahead of the head and an 8 x 0.3 x 1 m wall 4.704 m behind it. The replica (k = 2, a = 1,
    // 5 cars; `lpz_replica k=2 a=1 cars=5 env=1 T=30 print=2`) reaches the far wall at
    // t ~ 4.5 s, comes back, turns at the near wall at t ~ 10 s, turns again at the far wall
    // at t ~ 14 s and then leaves diagonally. Pinned here: two reversals within 15 s.
    SimSpec s = straight_train();
    s.car.k = 2;
    s.numerics.duration = 15;
    s.numerics.record_rate = 20;
    snake::WallSpec front, back;
    front.x = 4.296 + front.thickness / 2;
    front.length = 10;
    front.height = 1.5;
    front.angle = M_PI / 2;
    back.x = -(4.704 + back.thickness / 2);
    back.length = 8;
    back.height = 1.0;
    back.angle = M_PI / 2;
    s.arena.walls = {front, back};
    const auto r = snake::simulate(s);
    REQUIRE(r.status == snake::RunStatus::ok);
    // the head's x: up to the far wall, down towards the near one, up again
    std::size_t i = 0;
    const std::size_t n = r.samples();
    auto x = [&](std::size_t j) { return r.head_pose[4 * j]; };
    double high = -1e9;
    while (i < n && x(i) < 4.296 - 1.5) ++i;  // reached the far wall's neighbourhood
    REQUIRE(i < n);
    for (; i < n && x(i) > high - 0.5; ++i) high = std::max(high, x(i));  // until clearly on the way back
    INFO("turned at x = " << high << " (far wall face 4.296)");
    CHECK(high < 4.296);  // never through it
    double low = 1e9;
    std::size_t turn = n;
    for (std::size_t j = i; j < n; ++j)
        if (x(j) < low) {
            low = x(j);
            turn = j;
        }
    INFO("turned back at x = " << low << " (near wall face -4.704), t = " << (turn < n ? r.t[turn] : -1.0));
    CHECK(low < -2.0);    // it ran back towards the near wall
    CHECK(low > -4.704);  // and did not pass it
    REQUIRE(turn < n);
    CHECK(x(n - 1) > low + 2.0);  // and turned once more
}

TEST_CASE("a ramp is climbed: the train rises on it by its grade", "[engine][arena][ramp]") {
    SimSpec s = straight_train();
    snake::RampSpec ramp;  // foot line across +x at x = 1, rising ahead at 2 %
    ramp.x = 1.0;
    ramp.grade = 0.02;
    s.arena.ramps.push_back(ramp);
    snake::Simulation sim(s);
    double p0[3], v0[3], p[3], v[3];
    sim.centre_of_mass(p0, v0);
    sim.advance(12.0);
    sim.centre_of_mass(p, v);
    INFO("centre of mass from (" << p0[0] << ", " << p0[2] << ") to (" << p[0] << ", " << p[2] << ")");
    REQUIRE(sim.status() == snake::RunStatus::ok);
    REQUIRE(p[0] > ramp.x + 1.0);  // well onto the ramp
    // on the ramp the train stands on the plane z = grade (x - foot), at the height it has on flat ground
    CHECK(p[2] - p0[2] == Approx(ramp.grade * (p[0] - ramp.x)).margin(0.01));
}

TEST_CASE("a ramp too steep to climb turns the train round", "[engine][arena][ramp]") {
    SimSpec s = straight_train();
    s.numerics.duration = 12;
    snake::RampSpec ahead;  // a 1:2 slope ahead: too steep to climb
    ahead.x = 2.0;
    ahead.grade = 0.5;
    s.arena.ramps.push_back(ahead);
    const auto r = snake::simulate(s);
    REQUIRE(r.status == snake::RunStatus::ok);
    double max_head = -1e9;
    for (std::size_t i = 0; i < r.samples(); ++i) max_head = std::max(max_head, r.head_pose[4 * i]);
    const double end_x = r.head_pose[4 * (r.samples() - 1)];
    INFO("head reached x = " << max_head << ", ended at " << end_x);
    CHECK(max_head > ahead.x);       // it ran onto the ramp
    CHECK(max_head < ahead.x + 1.0); // but not far up it (0.5 m up a 1:2 slope at most)
    CHECK(end_x < max_head - 2.0);   // and came back down and ran off the other way
}
