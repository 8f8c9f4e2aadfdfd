// The controller's equations against hand-computed values, and the torque sign convention.
#include "engine/controller.hpp"
#include "engine/wheel/model.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::NeuronParams;

TEST_CASE("rod force F = k sin(phi) (tanh(a x) - cos(phi)) at hand-computed points", "[controller]") {
    NeuronParams p;
    p.a = 1.0;
    p.k = 2.0;
    // phi = -pi/3, x = 0: F = 2 * (-sqrt(3)/2) * (0 - 1/2) = sqrt(3)/2
    CHECK(snake::rod_force(p, 0.0, -M_PI / 3) == Approx(std::sqrt(3.0) / 2).epsilon(1e-14));
    // phi = pi/2, x = 0.5: F = 2 * 1 * (tanh(0.5) - 0) = 0.9242343145200195
    CHECK(snake::rod_force(p, 0.5, M_PI / 2) == Approx(0.9242343145200195).epsilon(1e-14));
    // phi = 0: no tangential force whatever x (the rod is along the crank)
    CHECK(snake::rod_force(p, 0.7, 0.0) == 0.0);
    // a = 0.5, k = 5, phi = 2, x = -0.3: 5 sin 2 (tanh(-0.15) - cos 2)
    p.a = 0.5;
    p.k = 5.0;
    CHECK(snake::rod_force(p, -0.3, 2.0) == Approx(5 * std::sin(2.0) * (std::tanh(-0.15) - std::cos(2.0))));
}

TEST_CASE("wheel torque R (F - f_w omega) and its sign convention", "[controller]") {
    NeuronParams p;
    p.a = 1.0;
    p.k = 2.0;
    p.radius = 0.04;
    p.friction = 0.002;
    // The original's start (phi = -pi/3, x = 0, at rest) pushes forward: positive torque.
    CHECK(snake::wheel_torque(p, 0.0, -M_PI / 3, 0.0) == Approx(0.04 * std::sqrt(3.0) / 2));
    CHECK(snake::wheel_torque(p, 0.0, -M_PI / 3, 0.0) > 0);
    // The mirrored start pushes backward by exactly as much (time-reversal symmetry).
    CHECK(snake::wheel_torque(p, 0.0, M_PI / 3, 0.0) == Approx(-0.04 * std::sqrt(3.0) / 2));
    // Friction opposes the rotation: at phi = 0 (F = 0) torque = -R f_w omega.
    CHECK(snake::wheel_torque(p, 0.3, 0.0, 10.0) == Approx(-0.04 * 0.002 * 10.0));
    CHECK(snake::wheel_torque(p, 0.3, 0.0, -10.0) == Approx(0.04 * 0.002 * 10.0));
}

TEST_CASE("torque is odd under (phi and omega) -> (-phi and -omega) at equal x", "[controller]") {
    NeuronParams p;
    p.a = 1.3;
    p.k = 3.0;
    for (double phi : {-2.5, -1.0, 0.2, 1.7, 3.0})
        for (double x : {-0.8, 0.0, 0.4})
            for (double w : {-20.0, 0.0, 5.0})
                CHECK(snake::wheel_torque(p, x, -phi, -w) == Approx(-snake::wheel_torque(p, x, phi, w)).margin(1e-15));
}

TEST_CASE("membrane update solves tau dx/dt = cos(phi) - x exactly for held phi", "[controller]") {
    const double tau = 0.05, h = 0.001, phi = 0.4;
    const double decay = snake::membrane_decay(h, tau);
    CHECK(decay == Approx(std::exp(-0.02)));
    // One step from x = 0: x = cos(phi) (1 - e^{-h/tau})
    CHECK(snake::advance_membrane(0.0, phi, decay) == Approx(std::cos(phi) * (1 - std::exp(-0.02))));
    // Within O((h/tau)^2) of the original's explicit Euler step x += h/tau (cos phi - x)
    const double euler = 0.0 + h / tau * (std::cos(phi) - 0.0);
    CHECK(std::fabs(snake::advance_membrane(0.0, phi, decay) - euler) < 0.5 * (h / tau) * (h / tau));
    // 1000 steps (20 tau) relax x to cos(phi)
    double x = -1.0;
    for (int i = 0; i < 1000; ++i) x = snake::advance_membrane(x, phi, decay);
    CHECK(x == Approx(std::cos(phi)).margin(1e-8));
    // A fixpoint stays put.
    CHECK(snake::advance_membrane(std::cos(phi), phi, decay) == Approx(std::cos(phi)).epsilon(1e-15));
}

TEST_CASE("the controller and the isolated-wheel theory use the same force law", "[controller][wheel]") {
    // The wheel theory's angular acceleration times I plus f omega is the controller's rod
    // force for R = 1: one law, two models.
    snake::wheel::Params w;
    w.a = 1.3;
    w.k = 2.7;
    w.I = 0.25;
    w.f = 0.5;
    NeuronParams c;
    c.a = w.a;
    c.k = w.k;
    c.radius = 1.0;
    c.friction = w.f;
    for (double x : {-0.8, 0.0, 0.35}) {
        for (double phi : {-2.0, -M_PI / 3, 0.4, 2.9}) {
            const double omega = 1.7;
            const auto ds = snake::wheel::field(w, snake::wheel::State(x, phi, omega));
            CHECK(ds[2] * w.I == Approx(snake::wheel_torque(c, x, phi, omega)).epsilon(1e-14));
            // and the Jacobian's force derivatives against finite differences of the same law
            const auto j = snake::wheel::jacobian(w, snake::wheel::State(x, phi, omega));
            const double h = 1e-6;
            CHECK(j(2, 0) * w.I == Approx((snake::rod_force(w.k, w.a, x + h, phi) - snake::rod_force(w.k, w.a, x - h, phi)) / (2 * h)).epsilon(1e-7).margin(1e-8));
            CHECK(j(2, 1) * w.I == Approx((snake::rod_force(w.k, w.a, x, phi + h) - snake::rod_force(w.k, w.a, x, phi - h)) / (2 * h)).epsilon(1e-7).margin(1e-8));
        }
    }
}
