// The isolated wheel of the paper (Eq. 3, Sect. "Theory for an isolated single wheel") as a
// three-dimensional flow in s = (x, phi, omega), with R = 1:
//
//   tau dx/dt   = cos(phi) - x
//       dphi/dt = omega
//   I  domega/dt = k (tanh(a x) - cos(phi)) sin(phi) - f omega
//
// Convention (docs/wheel_theory.md): k and f are as written here, with the moment of
// inertia I explicit; the paper's Jacobian (its Eq. 5) uses k/I and f/I ("k and f relative
// to I"). With tau = 0.2, I = 0.25, f = 0.5 this convention gives the Hopf point
// k_H = 70/38 for a = 1.5. No Bullet here: plain doubles and Eigen.
//
// Errors: pure functions of numbers; they throw nothing.
#pragma once

#include <Eigen/Dense>

namespace snake::wheel {

struct Params {
    double a = 1.5;     ///< neuron gain
    double k = 1.0;     ///< rod spring constant
    double tau = 0.2;   ///< membrane time constant
    double I = 0.25;    ///< moment of inertia
    double f = 0.5;     ///< friction coefficient
};

using State = Eigen::Vector3d;   ///< (x, phi, omega)
using Jac = Eigen::Matrix3d;

/// ds/dt.
State field(const Params& p, const State& s);
/// The analytic Jacobian d(ds/dt)/ds (the paper's Eq. 5 with k/I and f/I).
Jac jacobian(const Params& p, const State& s);
/// The symmetry (x, phi, omega) -> (x, -phi, -omega) that maps solutions to solutions.
inline State mirror(const State& s) { return State(s[0], -s[1], -s[2]); }

}  // namespace snake::wheel
