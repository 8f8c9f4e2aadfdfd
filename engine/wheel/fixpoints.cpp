#include "engine/wheel/fixpoints.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include "base/constants.hpp"

#include <cmath>

namespace snake::wheel {

namespace {

constexpr double kTol = 1e-9;  // |Re lambda| below this: not hyperbolic
}  // namespace

const char* to_string(FixType t) {
    switch (t) {
        case FixType::stable_node: return "stable node";
        case FixType::stable_focus: return "stable focus";
        case FixType::saddle: return "saddle";
        case FixType::saddle_focus: return "saddle-focus";
        case FixType::unstable_node: return "unstable node";
        case FixType::unstable_focus: return "unstable focus";
        case FixType::nonhyperbolic: return "non-hyperbolic";
    }
    return "?";
}

double self_consistent_x(double a) {
    if (a <= 1) return 0;
    // g(x) = tanh(a x) - x: g > 0 just above 0, g(1) < 0. Bisection, then Newton polish.
    double lo = 1e-12, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (lo + hi);
        (std::tanh(a * m) - m > 0 ? lo : hi) = m;
    }
    double x = 0.5 * (lo + hi);
    for (int i = 0; i < 3; ++i) {
        const double y = std::tanh(a * x);
        x -= (y - x) / (a * (1 - y * y) - 1);
    }
    return x;
}

Fixpoint classify(const Params& p, const State& s) {
    Eigen::EigenSolver<Jac> es(jacobian(p, s));
    Eigen::Vector3cd ev = es.eigenvalues();
    std::sort(ev.data(), ev.data() + 3, [](const auto& a, const auto& b) { return a.real() > b.real(); });
    Fixpoint fp{s, ev, FixType::nonhyperbolic, 0};
    bool complex = false, marginal = false;
    for (int i = 0; i < 3; ++i) {
        if (ev[i].real() > kTol) ++fp.unstable_dim;
        if (std::fabs(ev[i].real()) <= kTol) marginal = true;
        if (std::fabs(ev[i].imag()) > kTol) complex = true;
    }
    if (marginal) return fp;
    if (fp.unstable_dim == 0) fp.type = complex ? FixType::stable_focus : FixType::stable_node;
    else if (fp.unstable_dim == 3) fp.type = complex ? FixType::unstable_focus : FixType::unstable_node;
    else fp.type = complex ? FixType::saddle_focus : FixType::saddle;
    return fp;
}

std::vector<Fixpoint> fixpoints(const Params& p) {
    std::vector<double> phis = {0.0, kPi, kPi / 2, -kPi / 2};
    const double xs = self_consistent_x(p.a);
    if (xs > 0) {
        const double p1 = std::acos(xs);  // x = x* at +-p1, x = -x* at +-(pi - p1)
        phis.insert(phis.end(), {p1, -p1, kPi - p1, -(kPi - p1)});
    }
    std::sort(phis.begin(), phis.end());
    std::vector<Fixpoint> out;
    for (double phi : phis) out.push_back(classify(p, State(std::cos(phi), phi, 0.0)));
    return out;
}

Eigen::Vector3d unstable_direction(const Params& p, const State& s) {
    Eigen::EigenSolver<Jac> es(jacobian(p, s));
    int best = 0;
    for (int i = 1; i < 3; ++i)
        if (es.eigenvalues()[i].real() > es.eigenvalues()[best].real()) best = i;
    Eigen::Vector3d v = es.eigenvectors().col(best).real();
    return v.normalized();
}

}  // namespace snake::wheel
