#include "engine/wheel/report.hpp"

#include "base/format.hpp"

#include <algorithm>
#include <cmath>

namespace snake::wheel {

namespace {

std::string eigenvalues_text(const Eigen::Vector3cd& ev) {
    std::string s;
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(ev[i].imag()) > 1e-12) s += strprintf("%s%.6g%+.6gi", i ? ", " : "", ev[i].real(), ev[i].imag());
        else s += strprintf("%s%.6g", i ? ", " : "", ev[i].real());
    }
    return s;
}

}  // namespace

std::string params_text(const Params& p) {
    return strprintf("# isolated wheel: a = %g, tau = %g, I = %g, f = %g  (tau x' = cos phi - x, I w' = k (tanh(a x) - cos "
                     "phi) sin phi - f w)\n",
                     p.a, p.tau, p.I, p.f);
}

std::string fixpoints_text(const Params& p, const std::vector<Fixpoint>& fixpoints) {
    std::string t = strprintf("# k = %g\n%10s %10s  %-16s %s\n", p.k, "phi", "x", "type", "eigenvalues");
    for (const Fixpoint& fp : fixpoints)
        t += strprintf("%10.6f %10.6f  %-16s %s\n", fp.s[1], fp.s[0], to_string(fp.type), eigenvalues_text(fp.eigenvalues).c_str());
    return t;
}

std::string to_text(const Cycle& c) {
    return strprintf("%-10s k=%-10.6g period=%-10.6g mean_omega=%-10.6g omega=[%.4g, %.4g] phi=[%.4g, %.4g] |mu|=%.3g, %.3g %s\n",
                     to_string(c.kind), c.k, c.period, c.mean_omega, c.omega_min, c.omega_max, c.phi_min, c.phi_max,
                     std::abs(c.multipliers[0]), std::abs(c.multipliers[1]), c.stable ? "stable" : "unstable");
}

std::string to_text(const Diagram& d, const Params& p) {
    std::string t = strprintf("pitchfork        a_c = %g: %s\n", kPitchforkA,
                              p.a > kPitchforkA ? "a > a_c, three fixpoints around phi = +-pi/2"
                                                : "a <= a_c, one fixpoint (a saddle) at phi = +-pi/2");
    if (p.a > 1) t += strprintf("HB               k_H = %.10g (Hopf of the x = 0 fixpoint, closed form)\n", d.k_hopf);
    for (const FoundConnection& f : d.connections) {
        if (f.crossing.found)
            t += strprintf("%-16s k = %.10g (unstable manifold of the saddle at phi = %.6g reaches the saddle at %.6g)\n",
                           f.connection.name.c_str(), f.crossing.k, f.connection.from_phi, f.connection.target_phi);
        else
            t += strprintf("%-16s not found: %s\n", f.connection.name.c_str(), f.crossing.note.c_str());
    }
    if (!d.rotating_found) t += strprintf("SNC              no rotating cycle at k = %g to start from\n", d.k_start);
    for (const auto& [name, b] : d.branches) {
        if (name == "rotating") {
            for (double f : b.folds)
                t += strprintf("SNC              k = %.10g (saddle-node of rotating cycles: the stable locomotion cycle "
                               "ends below)\n",
                               f);
            double lo = d.k_start, hi = d.k_start;
            for (const Cycle& c : b.points) {
                lo = std::min(lo, c.k);
                hi = std::max(hi, c.k);
            }
            t += strprintf("                 rotating branch followed from k = %g over [%.6g, %.6g], %zu points; %s\n",
                           d.k_start, lo, hi, b.points.size(), b.end.c_str());
        } else {
            t += strprintf("                 librating branch from k = %g (born at HB): %zu points up to k = %.6g; %s\n",
                           d.k_hopf * 1.02, b.points.size(), b.points.back().k, b.end.c_str());
        }
    }
    return t;
}

}  // namespace snake::wheel
