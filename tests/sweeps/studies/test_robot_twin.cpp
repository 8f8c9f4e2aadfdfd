// The Bullet robot as a TwinSystem: exact zero difference for an undisplaced twin, the
// tangent coordinates round-trip, and the plane's symmetries factored out.
#include "sweeps/studies/robot_twin.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::RobotTwin;
using snake::SimSpec;

namespace {
SimSpec five_cars() {
    SimSpec s;
    s.cars = 5;
    s.car.k = 2.0;
    s.numerics.duration = 10;
    return s;
}
}  // namespace

TEST_CASE("an undisplaced twin is the reference bit for bit", "[sweeps][twin]") {
    RobotTwin t(five_cars());
    CHECK(t.dimension() == 12 * 15 + 10);  // 5 bodies and 10 wheels; 10 potentials
    t.advance_reference(0.5);
    t.place_twin(*t.snapshot(), std::vector<double>(static_cast<std::size_t>(t.dimension()), 0.0));
    t.advance_reference(0.5);
    t.advance_twin(0.5);
    for (double x : t.difference()) CHECK(x == 0.0);
    CHECK(t.observable(true) == t.observable(false));
    CHECK(t.healthy());
}

TEST_CASE("a displacement comes back from the difference and grows from there", "[sweeps][twin]") {
    RobotTwin t(five_cars());
    t.advance_reference(1.0);
    const int n = t.dimension();
    const std::vector<double> d = snake::random_direction(n, 3);
    std::vector<double> small = d;
    for (auto& x : small) x *= 1e-8;
    t.place_twin(*t.snapshot(), small);
    // difference() of the just-placed twin: its first car is moved back onto the reference's
    // in the plane (the symmetry), so compare the other coordinates
    const snake::SimulationState a = t.reference().save_state();
    const snake::SimulationState b = RobotTwin::plus(a, small, 0.04);
    const std::vector<double> back = RobotTwin::minus(b, a, 0.04);
    REQUIRE(back.size() == small.size());
    for (std::size_t i = 0; i < back.size(); ++i) CHECK(back[i] == Approx(small[i]).margin(1e-15));
    t.advance_reference(0.5);
    t.advance_twin(0.5);
    const double dist = snake::norm2(t.difference());
    CHECK(dist > 0);
    CHECK(dist < 1e-4);
}

TEST_CASE("a train moved rigidly in the plane is no different on open flat ground", "[sweeps][twin]") {
    RobotTwin t(five_cars());
    t.advance_reference(1.0);
    const snake::SimulationState a = t.reference().save_state();
    // the whole train turned by 0.3 rad about z and shifted by (2, -1) m
    snake::SimulationState b = a;
    const double c = std::cos(0.3), s = std::sin(0.3);
    for (snake::BodyState& body : b.bodies) {
        const double x = body.origin[0], y = body.origin[1];
        body.origin[0] = c * x - s * y + 2;
        body.origin[1] = s * x + c * y - 1;
        auto turn = [&](std::array<double, 3>& v) {
            const double vx = v[0], vy = v[1];
            v[0] = c * vx - s * vy;
            v[1] = s * vx + c * vy;
        };
        turn(body.velocity);
        turn(body.angular_velocity);
        std::array<double, 9> m = body.basis;
        for (int col = 0; col < 3; ++col) {
            m[static_cast<std::size_t>(col)] = c * body.basis[static_cast<std::size_t>(col)] -
                                               s * body.basis[static_cast<std::size_t>(3 + col)];
            m[static_cast<std::size_t>(3 + col)] = s * body.basis[static_cast<std::size_t>(col)] +
                                                   c * body.basis[static_cast<std::size_t>(3 + col)];
        }
        body.basis = m;
    }
    const auto raw = RobotTwin::minus(b, a, 0.04);
    CHECK(snake::norm2(raw) > 10);  // in world coordinates they are far apart
    const auto d = RobotTwin::minus(RobotTwin::aligned(b, a, true, true), a, 0.04);
    CHECK(snake::norm2(d) < 1e-9);
    // translation only (e.g. on a slope, where turning changes the gravity's direction)
    const auto shifted = RobotTwin::minus(RobotTwin::aligned(b, a, true, false), a, 0.04);
    CHECK(snake::norm2(shifted) > 1);
}
