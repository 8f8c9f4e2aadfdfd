#include "engine/wheel/diagram.hpp"

#include "base/constants.hpp"
#include "engine/wheel/fixpoints.hpp"
#include "engine/wheel/flow.hpp"

#include <algorithm>
#include <cmath>

namespace snake::wheel {

std::vector<Cycle> stable_cycles(const Params& p, double omega0) {
    std::vector<Cycle> out;
    const Cycle r = settle_rotating(p, omega0);
    if (r.converged) out.push_back(r);
    if (p.a > 1) {
        const Cycle l = settle_librating(p, kPi / 2);
        if (l.converged) out.push_back(l);
    }
    return out;
}

Diagram bifurcation_diagram(const Params& p, const DiagramOptions& opt) {
    Diagram d;
    d.p = p;
    d.options = opt;
    double k_top = 0;
    if (p.a > 1) {
        d.k_hopf = hopf_k(p);
        k_top = d.k_hopf;
    }
    for (const Connection& c : route_connections(p.a)) {
        const Crossing x = connection_k(p, c, opt.k_lo, opt.k_hi);
        if (x.found) k_top = std::max(k_top, x.k);
        d.connections.push_back({c, x});
    }
    ContinuationOptions co;
    co.k_min = opt.k_lo;
    co.k_max = opt.k_hi;
    co.max_points = opt.max_points;
    Params ps = p;
    ps.k = opt.k_start > 0 ? opt.k_start : std::max(1.0, 1.3 * k_top);
    d.k_start = ps.k;
    const Cycle rot = settle_rotating(ps, opt.omega0);
    if (rot.converged) {
        d.rotating_found = true;
        d.branches.emplace_back("rotating", continue_cycle(ps, rot, -1, co));
    }
    if (p.a > 1) {
        Params pl = p;
        pl.k = d.k_hopf * 1.02;
        const Cycle lib = settle_librating(pl, kPi / 2);
        if (lib.converged) d.branches.emplace_back("librating", continue_cycle(pl, lib, +1, co));
    }
    return d;
}

void write_diagram_csv(std::ostream& o, const Diagram& d) {
    const Params& p = d.p;
    o << "# bifurcation diagram of the isolated wheel, a=" << p.a << " tau=" << p.tau << " I=" << p.I << " f=" << p.f
      << "\nbranch,kind,k,stable,mean_omega,omega_min,omega_max,phi_min,phi_max,period,mu1,mu2\n";
    o.precision(12);
    for (const auto& [name, b] : d.branches)
        for (const Cycle& c : b.points)
            o << name << "," << to_string(c.kind) << "," << c.k << "," << c.stable << "," << c.mean_omega << ","
              << c.omega_min << "," << c.omega_max << "," << c.phi_min << "," << c.phi_max << "," << c.period << ","
              << std::abs(c.multipliers[0]) << "," << std::abs(c.multipliers[1]) << "\n";
    // stationary branches: omega = 0 at every fixpoint, stability from the eigenvalues
    for (int i = 0; i <= 400; ++i) {
        Params q = p;
        q.k = d.options.k_lo + (d.options.k_hi - d.options.k_lo) * i / 400.0;
        for (const Fixpoint& fp : fixpoints(q))
            o << "fixpoint phi=" << fp.s[1] << ",fixpoint," << q.k << "," << fp.stable() << ",0,0,0," << fp.s[1] << ","
              << fp.s[1] << ",0,0,0\n";
    }
}

int write_portrait_csv(std::ostream& o, const Params& p, double omega0) {
    o << "# phase portrait of the isolated wheel, a=" << p.a << " k=" << p.k << " tau=" << p.tau << " I=" << p.I
      << " f=" << p.f << "\ncurve,kind,t,x,phi,omega\n";
    o.precision(10);
    int curve = 0;
    auto emit = [&](const char* kind, const std::vector<State>& pts, double dt) {
        for (std::size_t i = 0; i < pts.size(); ++i)
            o << curve << "," << kind << "," << i * dt << "," << pts[i][0] << "," << pts[i][1] << "," << pts[i][2] << "\n";
        ++curve;
    };
    const double dt = 0.01;
    // sample trajectories from a grid of starts at rest and in motion
    for (double phi0 : {-2.5, -1.0, 0.5, 2.0})
        for (double w0 : {-8.0, -3.0, 3.0, 8.0}) {
            std::vector<State> pts;
            integrate(p, State(std::cos(phi0), phi0, w0), 20, nullptr, {}, dt, &pts);
            emit("trajectory", pts, dt);
        }
    // both branches of the unstable manifold of every saddle with a 1-D unstable manifold
    for (const Fixpoint& fp : fixpoints(p)) {
        if (fp.type != FixType::saddle || fp.unstable_dim != 1) continue;
        const Eigen::Vector3d v = unstable_direction(p, fp.s);
        for (double sgn : {1.0, -1.0}) {
            std::vector<State> pts;
            integrate(p, fp.s + sgn * 1e-6 * v, 30, nullptr, {}, dt, &pts);
            emit("unstable_manifold", pts, dt);
        }
        std::vector<State> one{fp.s};
        emit("saddle", one, 0);
    }
    for (const Fixpoint& fp : fixpoints(p))
        if (fp.stable()) {
            std::vector<State> one{fp.s};
            emit("stable_fixpoint", one, 0);
        }
    for (const Cycle& c : stable_cycles(p, omega0)) {
        std::vector<State> pts;
        integrate(p, State(c.x, c.section_phi, c.omega), c.period, nullptr, {}, c.period / 400, &pts);
        emit(c.kind == CycleKind::rotating ? "rotating_cycle" : "librating_cycle", pts, c.period / 400);
    }
    return curve;
}

}  // namespace snake::wheel
