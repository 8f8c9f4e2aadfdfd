#include "engine/wheel/bifurcations.hpp"

#include "engine/wheel/fixpoints.hpp"
#include "engine/wheel/flow.hpp"

#include "base/constants.hpp"

#include <cmath>
#include <limits>

namespace snake::wheel {

namespace {

constexpr double kStart = 1e-8;  // distance from the saddle along its unstable direction
}  // namespace

double hopf_k(const Params& p) {
    if (p.a <= 1) return std::numeric_limits<double>::quiet_NaN();
    const double F = p.f / p.I, g = 1.0 / p.tau;
    const double K = F * (F + g) / (p.tau * (F + p.a * g));
    return K * p.I;
}

std::vector<Connection> route_connections(double a) {
    if (a <= 1) return {{"het", kPi / 2, 0.0, +1, 3 * kPi / 2}};
    const double xs = self_consistent_x(a), p1 = std::acos(xs);
    // Both from the saddle (x*, p1) along its branch with omega > 0: below SHE it turns back
    // before the saddle at pi - p1 (captured around pi/2), between SHE and HE it passes that
    // saddle and falls into the node at pi, above HE it passes the saddle at pi + p1.
    return {{"SHE", p1, xs, +1, kPi - p1}, {"HE", p1, xs, +1, kPi + p1}};
}

int fate(const Params& p, const Connection& c, double t_max) {
    const State saddle(c.from_x, c.from_phi, 0.0);
    Eigen::Vector3d v = unstable_direction(p, saddle);
    if (v[2] * c.direction < 0) v = -v;
    const State s0 = saddle + kStart * v;
    int verdict = 0;
    auto stop = [&](double, const State& s) {
        if (c.direction * (s[1] - c.target_phi) > 0) {
            verdict = +1;
            return true;
        }
        if (c.direction * s[2] < 0) {
            verdict = -1;
            return true;
        }
        return false;
    };
    FlowOptions opt;
    opt.abs_tol = opt.rel_tol = 1e-12;
    integrate(p, s0, t_max, nullptr, stop, 0, nullptr, opt);
    return verdict == 0 ? -1 : verdict;  // settling slowly onto a node counts as turning back
}

double bisect_fate(Params p, const Connection& c, double lo, double hi, int fate_lo, double rel_tol) {
    while (hi - lo > rel_tol * std::fabs(hi)) {
        const double m = 0.5 * (lo + hi);
        p.k = m;
        (fate(p, c) == fate_lo ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
}

Crossing connection_k(Params p, const Connection& c, double lo, double hi, double rel_tol) {
    Crossing out;
    p.k = lo;
    int f_lo = fate(p, c);
    p.k = hi;
    int f_hi = fate(p, c);
    if (f_lo == f_hi) {
        // scan for the first change of fate
        const int n = 200;
        double prev = lo;
        p.k = lo;
        int f_prev = f_lo;
        bool ok = false;
        for (int i = 1; i <= n; ++i) {
            const double k = lo + (hi - lo) * i / n;
            p.k = k;
            const int fk = fate(p, c);
            if (fk != f_prev) {
                lo = prev;
                hi = k;
                f_lo = f_prev;
                f_hi = fk;
                ok = true;
                break;
            }
            prev = k;
            f_prev = fk;
        }
        if (!ok) {
            out.note = "no change of fate for k in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
            return out;
        }
    }
    out.k = bisect_fate(p, c, lo, hi, f_lo, rel_tol);
    out.found = true;
    out.note = f_lo < 0 ? "turns back below, passes above" : "passes below, turns back above";
    return out;
}

}  // namespace snake::wheel
