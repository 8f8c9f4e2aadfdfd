// Self-organized locomotion of the 5-car train and its time-reversal symmetry.
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::SimSpec;

namespace {
SimSpec five_cars(double a, double k, bool reverse) {
    SimSpec s;
    s.cars = 5;
    s.controller.a = a;
    s.car.k = k;
    s.controller.reverse = reverse;
    s.numerics.duration = 150;   // the transient is long (docs/model.md); statistics over the last 50 s
    s.numerics.transient = 100;
    s.numerics.record_rate = 50;
    return s;
}
}  // namespace

TEST_CASE("5 cars with a = 1 and k = 2 on flat ground move and the mirrored start moves them the other way",
          "[engine][physics][locomotion]") {
    SimSpec f = five_cars(1, 2, false), r = five_cars(1, 2, true);
    for (SimSpec* s : {&f, &r}) {
        s->numerics.duration = 60;
        s->numerics.transient = 40;
    }
    const auto fwd = snake::simulate(f);
    const auto rev = snake::simulate(r);
    REQUIRE(fwd.status == snake::RunStatus::ok);
    REQUIRE(rev.status == snake::RunStatus::ok);
    INFO("forward: mean omega " << fwd.stats.mean_omega << " rad/s, v " << fwd.stats.mean_v_forward << " m/s");
    INFO("reverse: mean omega " << rev.stats.mean_omega << " rad/s, v " << rev.stats.mean_v_forward << " m/s");
    // Locomotion: a steady mean wheel speed clearly non-zero (the replica of the original:
    // about 30 rad/s at k = 2, tests/data/fidelity_oracle.tsv).
    CHECK(std::fabs(fwd.stats.mean_omega) > 20.0);
    CHECK(std::fabs(rev.stats.mean_omega) > 20.0);
    // The mirrored start (phi0 -> -phi0) is the time-reversed motion: until the train starts
    // to snake (a symmetry breaking that grows from round-off), every wheel turns the other
    // way at the same rate, and the train goes the other way.
    const std::size_t until = 3 * 50;  // 3 s at 50 Hz
    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < until * 10; ++i) {
        worst = std::max(worst, std::fabs(fwd.omega[i] + rev.omega[i]));
        scale = std::max(scale, std::fabs(fwd.omega[i]));
    }
    CHECK(scale > 5.0);
    CHECK(worst < 1e-2 * scale);
    CHECK(fwd.head_pose[4 * until] > 0.2);
    CHECK(rev.head_pose[4 * until] < -0.2);
}

TEST_CASE("below the critical k the train does not move and above it it does", "[engine][physics][locomotion]") {
    // a = 1: locomotion from rest sets in between k = 0.33 and k = 0.34 (docs/validation/fidelity.md;
    // the replica of the original: between 0.34 and 0.35).
    SimSpec below = five_cars(1, 0.3, false), above = five_cars(1, 0.45, false);
    for (SimSpec* s : {&below, &above}) {
        s->numerics.duration = 60;
        s->numerics.transient = 40;
    }
    const auto rb = snake::simulate(below), ra = snake::simulate(above);
    INFO("k = 0.3: " << rb.stats.mean_omega << " rad/s; k = 0.45: " << ra.stats.mean_omega << " rad/s");
    CHECK(std::fabs(rb.stats.mean_omega) < 0.1);
    CHECK(ra.stats.mean_omega > 10.0);
}

TEST_CASE("warm-started solver rows reach the converged train in a few iterations", "[engine][physics]") {
    // docs/validation/convergence.md: every solver row starts from its last impulse (warm start), so 3
    // sweeps give the snaking train at k = 1 within 1 % of 40 (measured 0.5 %, 20-30 s after
    // the start); from zero (Bullet's treatment of friction and joint rows) 3 sweeps run it
    // 3.7 % slow.
    SimSpec s = five_cars(1, 1, false);
    s.numerics.duration = 30;
    s.numerics.transient = 20;
    SimSpec many = s, cold = s;
    s.numerics.solver_iterations = 3;
    many.numerics.solver_iterations = 40;
    cold.numerics.solver_iterations = 3;
    cold.numerics.warm_start = 0;
    const double w = snake::simulate(s).stats.mean_abs_omega, m = snake::simulate(many).stats.mean_abs_omega,
                 c = snake::simulate(cold).stats.mean_abs_omega;
    INFO("3 sweeps " << w << ", 40 sweeps " << m << ", 3 sweeps from zero " << c << " rad/s");
    CHECK(m > 25);
    CHECK(std::fabs(w - m) < 0.01 * m);
    CHECK(std::fabs(c - m) > 0.02 * m);
}

TEST_CASE("regular modes are converged in the step and the solver iterations", "[engine][physics][slow]") {
    // docs/validation/convergence.md: halving dt or doubling the iterations changes the steady mean
    // |omega| of the regular (snaking) modes by under 2 %, and 40 iterations without warm
    // start (the same solution, reached from zero) agree within 0.5 %. 300 s runs,
    // statistics over 200-300 s.
    struct Mode {
        double a, k, phi0;
    };
    for (const Mode m : {Mode{1.0, 0.6, -M_PI / 3}, Mode{1.0, 1.0, -M_PI / 3}}) {
        SimSpec s = five_cars(m.a, m.k, false);
        s.controller.phi0 = m.phi0;
        s.numerics.duration = 300;
        s.numerics.transient = 200;
        const double base = snake::simulate(s).stats.mean_abs_omega;
        SimSpec half = s, more = s, cold = s;
        half.numerics.dt /= 2;
        more.numerics.solver_iterations *= 2;
        cold.numerics.solver_iterations = 40;
        cold.numerics.warm_start = 0;
        const double h = snake::simulate(half).stats.mean_abs_omega, i = snake::simulate(more).stats.mean_abs_omega,
                     c = snake::simulate(cold).stats.mean_abs_omega;
        INFO("a = " << m.a << " k = " << m.k << ": " << base << " / dt/2 " << h << " / 2x iterations " << i
                    << " / 40 iterations without warm start " << c);
        CHECK(base > 10);
        CHECK(std::fabs(h - base) < 0.02 * base);
        CHECK(std::fabs(i - base) < 0.02 * base);
        CHECK(std::fabs(c - base) < 0.005 * base);
    }
}
