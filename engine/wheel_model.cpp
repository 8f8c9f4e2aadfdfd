#include "engine/wheel_model.hpp"

#include <cmath>

namespace snake::wheel {

State field(const Params& p, const State& s) {
    const double x = s[0], phi = s[1], w = s[2];
    const double c = std::cos(phi), sn = std::sin(phi);
    return State((c - x) / p.tau, w, (p.k * (std::tanh(p.a * x) - c) * sn - p.f * w) / p.I);
}

Jac jacobian(const Params& p, const State& s) {
    const double x = s[0], phi = s[1];
    const double c = std::cos(phi), sn = std::sin(phi), y = std::tanh(p.a * x);
    Jac j;
    j << -1.0 / p.tau, -sn / p.tau, 0.0,  //
        0.0, 0.0, 1.0,                     //
        p.k * p.a * (1 - y * y) * sn / p.I, p.k * (y * c + sn * sn - c * c) / p.I, -p.f / p.I;
    return j;
}

}  // namespace snake::wheel
