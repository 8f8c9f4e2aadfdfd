#include "engine/wheel/model.hpp"

#include "engine/force_law.hpp"

#include <cmath>

namespace snake::wheel {

State field(const Params& p, const State& s) {
    const double x = s[0], phi = s[1], w = s[2];
    return State((std::cos(phi) - x) / p.tau, w, (rod_force(p.k, p.a, x, phi) - p.f * w) / p.I);
}

Jac jacobian(const Params& p, const State& s) {
    const double x = s[0], phi = s[1];
    Jac j;
    j << -1.0 / p.tau, -std::sin(phi) / p.tau, 0.0,  //
        0.0, 0.0, 1.0,                                //
        rod_force_dx(p.k, p.a, x, phi) / p.I, rod_force_dphi(p.k, p.a, x, phi) / p.I, -p.f / p.I;
    return j;
}

}  // namespace snake::wheel
