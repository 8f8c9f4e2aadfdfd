// The passive mechanics: a train without drive stays at rest on flat ground and rolls
// down a slope with the acceleration of rolling bodies.
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::SimSpec;

TEST_CASE("k = 0 on flat ground: the train stays at rest", "[engine][physics]") {
    // "At rest" to within the sequential-impulse solver's residual at the default 10
    // iterations: the 5-car chain creeps by well under a millimetre per second (with 50
    // iterations it is still to 1e-5 m); a moving train does metres per second.
    for (int cars : {1, 5}) {
        SimSpec s;
        s.cars = cars;
        s.car.k = 0;
        s.numerics.duration = 10;
        const auto r = snake::simulate(s);
        INFO("cars = " << cars);
        REQUIRE(r.status == snake::RunStatus::ok);
        double max_drift = 0, max_omega = 0;
        for (double w : r.omega) max_omega = std::max(max_omega, std::fabs(w));
        for (std::size_t i = 1; i < r.samples(); ++i) {
            const double dx = r.com[3 * i] - r.com[0], dy = r.com[3 * i + 1] - r.com[1];
            max_drift = std::max(max_drift, std::hypot(dx, dy));
        }
        INFO("max |omega| " << max_omega << " rad/s, max drift " << max_drift << " m, mean speed "
                            << r.stats.mean_speed << " m/s");
        CHECK(max_omega < 0.5);       // rad/s (a moving train: tens of rad/s)
        CHECK(max_drift < 0.005);     // m in 10 s
        CHECK(r.stats.mean_speed < 1e-3);
        // x relaxes to cos(phi)
        CHECK(r.x.back() == Approx(std::cos(r.phi.back())).margin(0.02));
    }
}

TEST_CASE("a passive train rolls down a slope with the rolling-body acceleration", "[engine][physics]") {
    // M dv/dt = M g sin(theta) - sum I_w / R^2 dv/dt  =>  a = g sin(theta) M / (M + sum I_w / R^2)
    // with I_w = m_w R^2 / 2 per wheel; no drive (k = 0) and no wheel friction term.
    for (int cars : {1, 5}) {
        SimSpec s;
        s.cars = cars;
        s.car.k = 0;
        s.controller.wheel_friction = 0;
        s.arena.slope = 0.1;
        s.numerics.duration = 2.0;
        const double m = s.car.body_mass + 2 * s.car.wheel_mass;
        const double inertia_term = 2 * 0.5 * s.car.wheel_mass;  // sum I_w / R^2 per car
        const double theta = std::atan(s.arena.slope);
        const double expected = -s.arena.gravity * std::sin(theta) * m / (m + inertia_term);
        const auto r = snake::simulate(s);
        REQUIRE(r.status == snake::RunStatus::ok);
        // Least-squares slope of v_slope(t) over 0.5 .. 2 s (after the contact has settled).
        double st = 0, sv = 0, stt = 0, stv = 0;
        int n = 0;
        for (std::size_t i = 0; i < r.samples(); ++i)
            if (r.t[i] >= 0.5) {
                st += r.t[i];
                sv += r.v_slope[i];
                stt += r.t[i] * r.t[i];
                stv += r.t[i] * r.v_slope[i];
                ++n;
            }
        const double accel = (n * stv - st * sv) / (n * stt - st * st);
        INFO("cars = " << cars << ": measured " << accel << " m/s^2, predicted " << expected);
        CHECK(accel == Approx(expected).epsilon(0.10));
        // and it rolls straight down: no sideways drift
        CHECK(std::fabs(r.com[3 * (r.samples() - 1) + 1]) < 0.01);
    }
}

TEST_CASE("a run that blows up ends as diverged with a message and does not crash", "[engine]") {
    SimSpec s;
    s.cars = 3;
    s.numerics.duration = 5;
    s.numerics.max_speed = 0.05;  // the moving train exceeds it within a second
    const auto r = snake::simulate(s);
    CHECK(r.status == snake::RunStatus::diverged);
    CHECK(r.message.find("max_speed") != std::string::npos);
    CHECK(r.samples() < 500);  // it stopped early
    CHECK(r.samples() > 0);
    // an absurd drive on a featherweight train: whatever happens, a status, no crash
    SimSpec wild;
    wild.car.k = 1e5;
    wild.car.body_mass = 1e-3;
    wild.car.wheel_mass = 1e-4;
    wild.numerics.duration = 2;
    const auto w = snake::simulate(wild);
    CHECK((w.status == snake::RunStatus::diverged || w.status == snake::RunStatus::ok));
    for (double v : w.omega) CHECK(std::isfinite(v));
}
