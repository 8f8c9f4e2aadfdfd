// save_state / restore_state: a restored simulation continues bit for bit, against the replay
// oracle (replay_clone) and against the original, also after changes, with walls and boxes,
// into a used simulation, and for the single car whose body is a compound shape.
#include "engine/simulation.hpp"
#include "tests/engine/spec_for.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

using snake::SimSpec;
using snake::Simulation;

namespace {

using snake_test::spec_for;

// Everything a record holds that the dynamics produce.
void check_same(const snake::RunRecord& a, const snake::RunRecord& b) {
    REQUIRE(a.samples() == b.samples());
    CHECK(a.t == b.t);
    CHECK(a.omega == b.omega);
    CHECK(a.phi == b.phi);
    CHECK(a.x == b.x);
    CHECK(a.head_pose == b.head_pose);
    CHECK(a.tail_pose == b.tail_pose);
    CHECK(a.com == b.com);
    CHECK(a.joint_yaw == b.joint_yaw);
    CHECK(a.joint_pitch == b.joint_pitch);
    CHECK(a.hash() == b.hash());
}

// Runs `sim` to its end three ways: on, restored into a fresh simulation, replayed.
void check_three_ways(Simulation& sim) {
    const snake::SimulationState st = sim.save_state();
    const auto replay = sim.replay_clone();
    Simulation fresh(sim.spec());
    fresh.restore_state(st);
    CHECK(fresh.steps() == sim.steps());
    const auto on = sim.run();
    const auto restored = fresh.run();
    const auto replayed = replay->run();
    INFO("restored against the original");
    check_same(on, restored);
    INFO("replayed against the original");
    check_same(on, replayed);
}

}  // namespace

TEST_CASE("a state restored into a fresh simulation continues bit for bit (5 cars)", "[engine][state]") {
    Simulation sim(spec_for(2.0, 5, 4.0));
    sim.advance(1.5);
    CHECK(sim.contact_points() >= 20);  // two rim points per wheel: the cache is not empty
    check_three_ways(sim);
}

TEST_CASE("restore after set_drive and set_slope and a perturbation and restore of a restored one", "[engine][state]") {
    Simulation sim(spec_for(1.0, 3, 4.0));
    sim.advance(0.4);
    sim.set_drive(2.5, 1.2);
    sim.advance(0.3);
    sim.set_slope(0.04);
    sim.advance(0.3);
    sim.perturb_wheel(1, 1e-6, 0);
    sim.advance(0.2);
    // a restored simulation's own replay starts at its restore
    Simulation middle(sim.spec());
    middle.restore_state(sim.save_state());
    middle.advance(0.5);
    sim.advance(0.5);
    CHECK(middle.wheel(3).phi == sim.wheel(3).phi);
    check_three_ways(middle);
}

TEST_CASE("restore with a wall and a box in contact and into a used simulation", "[engine][state]") {
    SimSpec s = spec_for(3.0, 2, 6.0);
    snake::WallSpec wall;
    wall.x = 0.75;
    wall.angle = M_PI / 2;  // across the path
    s.arena.walls.push_back(wall);
    snake::BoxSpec box;
    box.x = 0.35;
    s.arena.boxes.push_back(box);
    Simulation sim(s);
    sim.advance(3.0);
    double p[3];
    sim.box_position(0, p);
    CHECK(p[0] > 0.36);  // the train has pushed the box: wheel-box or body-box contacts
    // into a simulation of the same spec that has its own past
    Simulation used(s);
    used.advance(2.0);
    used.restore_state(sim.save_state());
    const auto replay = sim.replay_clone();
    const auto a = sim.run(), b = used.run(), c = replay->run();
    check_same(a, b);
    check_same(a, c);
}

TEST_CASE("restore of a single car (compound body with support spheres)", "[engine][state]") {
    Simulation sim(spec_for(2.0, 1, 3.0));
    sim.advance(1.0);
    check_three_ways(sim);
}

TEST_CASE("clone() is a restore: O(1) in the simulated time and bit for bit", "[engine][state]") {
    Simulation sim(spec_for(2.0, 5, 3.0));
    sim.advance(2.0);
    const auto c = sim.clone();
    CHECK(c->steps() == sim.steps());
    check_same(sim.run(), c->run());
}

TEST_CASE("a state of another spec is refused and an edited state makes a twin", "[engine][state]") {
    Simulation five(spec_for(2.0, 5, 2.0)), three(spec_for(2.0, 3, 2.0));
    five.advance(0.5);
    CHECK_THROWS_AS(three.restore_state(five.save_state()), snake::InvalidSpec);

    snake::SimulationState st = five.save_state();
    st.wheels[0].x += 1e-9;
    st.bodies[0].origin[1] += 1e-9;
    Simulation twin(five.spec());
    twin.restore_state(st);
    five.advance(0.5);
    twin.advance(0.5);
    CHECK(twin.wheel(0).x != five.wheel(0).x);
    CHECK(std::fabs(twin.wheel(0).x - five.wheel(0).x) < 1e-4);
}

TEST_CASE("restore after pairs came and went (the solver's order is canonical)", "[engine][state]") {
    // A train that runs into a wall and reverses (t ~ 3 s): the wall's pairs are added to
    // the broadphase's pair cache and removed again (each removal moves the last pair into
    // the hole), so the original's pair order differs from a fresh world's.
    SimSpec s = spec_for(2.0, 5, 6.5);
    snake::WallSpec wall;
    wall.x = 1.0;
    wall.angle = M_PI / 2;
    s.arena.walls.push_back(wall);
    Simulation sim(s);
    sim.advance(3.0);
    double p[3], v[3];
    sim.centre_of_mass(p, v);
    CHECK(p[0] > 0.1);  // at the wall
    sim.advance(2.0);
    sim.centre_of_mass(p, v);
    CHECK(p[0] < -1.5);  // reversed, away from it
    check_three_ways(sim);
}

TEST_CASE("restore while the train presses on a wall", "[engine][state]") {
    SimSpec s = spec_for(2.0, 5, 4.0);
    snake::WallSpec wall;
    wall.x = 1.0;
    wall.angle = M_PI / 2;
    s.arena.walls.push_back(wall);
    Simulation sim(s);
    sim.advance(2.5);
    CHECK(sim.contact_points() > 20);  // the ground's 20 rim points and the wall's
    check_three_ways(sim);
}
