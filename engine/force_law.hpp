// The force law of the simulated rod (paper Eq. 2): the one definition shared by the
// robot's wheel controller (engine/controller.hpp) and the isolated-wheel theory
// (engine/wheel/model.cpp). Header-only, no dependencies.
//
//   F(x, phi) = k sin(phi) (tanh(a x) - cos(phi))      N (k in N; x, phi dimensionless / rad)
//
// Errors: pure functions of numbers; they throw nothing.
#pragma once

#include <cmath>

namespace snake {

/// F = k sin(phi) (tanh(a x) - cos(phi)).
inline double rod_force(double k, double a, double x, double phi) {
    return k * std::sin(phi) * (std::tanh(a * x) - std::cos(phi));
}

/// dF/dx = k a (1 - tanh^2(a x)) sin(phi).
inline double rod_force_dx(double k, double a, double x, double phi) {
    const double y = std::tanh(a * x);
    return k * a * (1 - y * y) * std::sin(phi);
}

/// dF/dphi = k (tanh(a x) cos(phi) + sin^2(phi) - cos^2(phi)).
inline double rod_force_dphi(double k, double a, double x, double phi) {
    const double c = std::cos(phi), s = std::sin(phi);
    return k * (std::tanh(a * x) * c + s * s - c * c);
}

}  // namespace snake
