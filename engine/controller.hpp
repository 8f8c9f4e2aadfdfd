// The one-neuron wheel controller of the paper (Eqs. 1-2), as pure functions.
//
//   tau dx/dt = cos(phi) - x          membrane potential x, time constant tau
//   y = tanh(a x)                     neural activity = target position x^(t)
//   F = k sin(phi) (y - cos(phi))     tangential force of the simulated rod, N
//   torque = R (F - f_w omega)        on the wheel about its axle, N m; minus that on the car body
//
// phi is the measured wheel angle (rad), omega its rate (rad/s). Positive torque turns
// the wheel in the +phi sense, which rolls the car forward. The start phi0 = -pi/3, x0 = 0
// gives F = k sin(-pi/3)(0 - 1/2) = +0.433 k > 0: the first push is forward.
//
// Errors: pure functions of numbers; they throw nothing.
#pragma once

#include "engine/force_law.hpp"

#include <cmath>

namespace snake {

struct NeuronParams {
    double a = 1.0;          ///< gain
    double tau = 0.05;       ///< s
    double k = 2.0;          ///< N
    double radius = 0.04;    ///< m, torque arm R
    double friction = 0.002; ///< f_w, N s/rad
};

/// Rod force F = k sin(phi) (tanh(a x) - cos(phi)), in N (engine/force_law.hpp).
inline double rod_force(const NeuronParams& p, double x, double phi) { return rod_force(p.k, p.a, x, phi); }

/// Wheel torque R (F - f_w omega), in N m.
inline double wheel_torque(const NeuronParams& p, double x, double phi, double omega) {
    return p.radius * (rod_force(p, x, phi) - p.friction * omega);
}

/// Advances tau dx/dt = cos(phi) - x over a controller period h with phi held fixed.
/// Exact for piecewise-constant input (zero-order hold), so stable for any h/tau; it
/// agrees with the original's explicit Euler step x += h/tau (cos phi - x) to O((h/tau)^2).
/// decay = exp(-h / tau) (membrane_decay), precomputed once per simulation.
inline double advance_membrane(double x, double phi, double decay) {
    const double target = std::cos(phi);
    return target + (x - target) * decay;
}

inline double membrane_decay(double h, double tau) { return std::exp(-h / tau); }

}  // namespace snake
