// snakesweep wheel fixpoints|bifurcations|cycles|portrait: the isolated wheel (paper Eq. 3).
#include "engine/wheel_bifurcations.hpp"
#include "engine/wheel_cycles.hpp"
#include "engine/wheel_fixpoints.hpp"
#include "engine/wheel_flow.hpp"
#include "sweeps/commands.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace snake {

namespace {

using namespace snake::wheel;
constexpr double kPi = 3.14159265358979323846;

struct WheelArgs {
    Params p;
    std::string output;
    double k_lo = 0.01, k_hi = 100, k_start = -1, omega0 = 10;
    int max_points = 2000;
};

void add_params(CLI::App* c, WheelArgs& a) {
    c->add_option("--a", a.p.a, "neuron gain a")->capture_default_str()->check(CLI::Range(0.0, 100.0));
    c->add_option("--k", a.p.k, "rod spring constant k")->capture_default_str()->check(CLI::Range(0.0, 1e6));
    c->add_option("--tau", a.p.tau, "membrane time constant")->capture_default_str()->check(CLI::PositiveNumber);
    c->add_option("--I", a.p.I, "moment of inertia I")->capture_default_str()->check(CLI::PositiveNumber);
    c->add_option("--f", a.p.f, "friction f")->capture_default_str()->check(CLI::NonNegativeNumber);
}

void print_params(const Params& p) {
    std::printf("# isolated wheel: a = %g, tau = %g, I = %g, f = %g  (tau x' = cos phi - x, I w' = k (tanh(a x) - cos "
                "phi) sin phi - f w)\n",
                p.a, p.tau, p.I, p.f);
}

std::string ev_text(const Eigen::Vector3cd& ev) {
    std::string s;
    char b[64];
    for (int i = 0; i < 3; ++i) {
        if (std::fabs(ev[i].imag()) > 1e-12) std::snprintf(b, sizeof b, "%s%.6g%+.6gi", i ? ", " : "", ev[i].real(), ev[i].imag());
        else std::snprintf(b, sizeof b, "%s%.6g", i ? ", " : "", ev[i].real());
        s += b;
    }
    return s;
}

int cmd_fixpoints(const WheelArgs& a) {
    print_params(a.p);
    std::printf("# k = %g\n%10s %10s  %-16s %s\n", a.p.k, "phi", "x", "type", "eigenvalues");
    for (const Fixpoint& fp : fixpoints(a.p))
        std::printf("%10.6f %10.6f  %-16s %s\n", fp.s[1], fp.s[0], to_string(fp.type), ev_text(fp.eigenvalues).c_str());
    return 0;
}

void print_cycle(const Cycle& c) {
    std::printf("%-10s k=%-10.6g period=%-10.6g mean_omega=%-10.6g omega=[%.4g, %.4g] phi=[%.4g, %.4g] |mu|=%.3g, %.3g %s\n",
                to_string(c.kind), c.k, c.period, c.mean_omega, c.omega_min, c.omega_max, c.phi_min, c.phi_max,
                std::abs(c.multipliers[0]), std::abs(c.multipliers[1]), c.stable ? "stable" : "unstable");
}

std::vector<Cycle> cycles_at(const Params& p, double omega0) {
    std::vector<Cycle> out;
    const Cycle r = settle_rotating(p, omega0);
    if (r.converged) out.push_back(r);
    if (p.a > 1) {
        const Cycle l = settle_librating(p, kPi / 2);
        if (l.converged) out.push_back(l);
    }
    return out;
}

int cmd_cycles(const WheelArgs& a) {
    print_params(a.p);
    const auto cs = cycles_at(a.p, a.omega0);
    if (cs.empty()) std::printf("no stable cycle found at k = %g (from a rotating start and, for a > 1, around pi/2)\n", a.p.k);
    for (const Cycle& c : cs) print_cycle(c);
    return 0;
}

int cmd_bifurcations(const WheelArgs& a) {
    const auto t0 = std::chrono::steady_clock::now();
    const Params& p = a.p;
    print_params(p);
    std::printf("pitchfork        a_c = %g: %s\n", kPitchforkA,
                p.a > kPitchforkA ? "a > a_c, three fixpoints around phi = +-pi/2"
                                  : "a <= a_c, one fixpoint (a saddle) at phi = +-pi/2");
    double k_top = 0;
    if (p.a > 1) {
        std::printf("HB               k_H = %.10g (Hopf of the x = 0 fixpoint, closed form)\n", hopf_k(p));
        k_top = hopf_k(p);
    }
    for (const Connection& c : route_connections(p.a)) {
        const Crossing x = connection_k(p, c, a.k_lo, a.k_hi);
        if (x.found) {
            std::printf("%-16s k = %.10g (unstable manifold of the saddle at phi = %.6g reaches the saddle at %.6g)\n",
                        c.name.c_str(), x.k, c.from_phi, c.target_phi);
            k_top = std::max(k_top, x.k);
        } else {
            std::printf("%-16s not found: %s\n", c.name.c_str(), x.note.c_str());
        }
    }
    std::vector<std::pair<std::string, Branch>> branches;
    ContinuationOptions opt;
    opt.k_min = a.k_lo;
    opt.k_max = a.k_hi;
    opt.max_points = a.max_points;
    Params ps = p;
    ps.k = a.k_start > 0 ? a.k_start : std::max(1.0, 1.3 * k_top);
    const Cycle rot = settle_rotating(ps, a.omega0);
    if (rot.converged) {
        Branch b = continue_cycle(ps, rot, -1, opt);
        for (double f : b.folds)
            std::printf("SNC              k = %.10g (saddle-node of rotating cycles: the stable locomotion cycle ends "
                        "below)\n",
                        f);
        double lo = ps.k, hi = ps.k;
        for (const Cycle& c : b.points) {
            lo = std::min(lo, c.k);
            hi = std::max(hi, c.k);
        }
        std::printf("                 rotating branch followed from k = %g over [%.6g, %.6g], %zu points; %s\n", ps.k, lo,
                    hi, b.points.size(), b.end.c_str());
        branches.emplace_back("rotating", std::move(b));
    } else {
        std::printf("SNC              no rotating cycle at k = %g to start from\n", ps.k);
    }
    if (p.a > 1) {
        Params pl = p;
        pl.k = hopf_k(p) * 1.02;
        const Cycle lib = settle_librating(pl, kPi / 2);
        if (lib.converged) {
            Branch b = continue_cycle(pl, lib, +1, opt);
            std::printf("                 librating branch from k = %g (born at HB): %zu points up to k = %.6g; %s\n", pl.k,
                        b.points.size(), b.points.back().k, b.end.c_str());
            branches.emplace_back("librating", std::move(b));
        }
    }
    if (!a.output.empty()) {
        std::ofstream o(a.output);
        if (!o) {
            std::fprintf(stderr, "snakesweep wheel: error: cannot write %s\n", a.output.c_str());
            return kExitBadInput;
        }
        o << "# bifurcation diagram of the isolated wheel, a=" << p.a << " tau=" << p.tau << " I=" << p.I << " f=" << p.f
          << "\nbranch,kind,k,stable,mean_omega,omega_min,omega_max,phi_min,phi_max,period,mu1,mu2\n";
        o.precision(12);
        for (const auto& [name, b] : branches)
            for (const Cycle& c : b.points)
                o << name << "," << to_string(c.kind) << "," << c.k << "," << c.stable << "," << c.mean_omega << ","
                  << c.omega_min << "," << c.omega_max << "," << c.phi_min << "," << c.phi_max << "," << c.period << ","
                  << std::abs(c.multipliers[0]) << "," << std::abs(c.multipliers[1]) << "\n";
        // stationary branches: omega = 0 at every fixpoint, stability from the eigenvalues
        for (int i = 0; i <= 400; ++i) {
            Params q = p;
            q.k = a.k_lo + (a.k_hi - a.k_lo) * i / 400.0;
            for (const Fixpoint& fp : fixpoints(q))
                o << "fixpoint phi=" << fp.s[1] << ",fixpoint," << q.k << "," << fp.stable() << ",0,0,0," << fp.s[1] << ","
                  << fp.s[1] << ",0,0,0\n";
        }
        std::printf("diagram          %s\n", a.output.c_str());
    }
    std::printf("# %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
}

int cmd_portrait(const WheelArgs& a) {
    if (a.output.empty()) {
        std::fprintf(stderr, "snakesweep wheel portrait: error: -o FILE.csv is required\n");
        return kExitBadInput;
    }
    std::ofstream o(a.output);
    if (!o) {
        std::fprintf(stderr, "snakesweep wheel: error: cannot write %s\n", a.output.c_str());
        return kExitBadInput;
    }
    const Params& p = a.p;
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
    for (const Cycle& c : cycles_at(p, a.omega0)) {
        std::vector<State> pts;
        integrate(p, State(c.x, c.section_phi, c.omega), c.period, nullptr, {}, c.period / 400, &pts);
        emit(c.kind == CycleKind::rotating ? "rotating_cycle" : "librating_cycle", pts, c.period / 400);
    }
    std::printf("portrait: %d curves -> %s\n", curve, a.output.c_str());
    return 0;
}

}  // namespace

CommandRunner add_wheel_command(CLI::App& app) {
    auto args = std::make_shared<WheelArgs>();
    CLI::App* cmd = app.add_subcommand("wheel", "the isolated wheel as a dynamical system (paper Eq. 3)");
    cmd->require_subcommand(1);
    CLI::App* fx = cmd->add_subcommand("fixpoints", "fixpoints, eigenvalues and types at one k");
    CLI::App* bf = cmd->add_subcommand("bifurcations", "critical values in k and a bifurcation diagram");
    CLI::App* cy = cmd->add_subcommand("cycles", "stable limit cycles at one k: period, mean omega, Floquet multipliers");
    CLI::App* pt = cmd->add_subcommand("portrait", "trajectories, unstable manifolds and cycles, for the (phi, omega) plane");
    for (CLI::App* c : {fx, bf, cy, pt}) add_params(c, *args);
    bf->add_option("--k-min", args->k_lo, "lower end of k searched")->capture_default_str();
    bf->add_option("--k-max", args->k_hi, "upper end of k searched")->capture_default_str();
    bf->add_option("--k-start", args->k_start, "k of the rotating cycle the continuation starts from (default: 1.3 x the "
                                               "largest critical k)");
    bf->add_option("--max-points", args->max_points, "continuation points per branch")->capture_default_str();
    bf->add_option("-o,--output", args->output, "bifurcation diagram (CSV)")->type_name("FILE.csv");
    pt->add_option("-o,--output", args->output, "portrait (CSV: curve, kind, t, x, phi, omega)")->type_name("FILE.csv");
    for (CLI::App* c : {bf, cy, pt}) c->add_option("--omega0", args->omega0, "initial omega of the rotating start")->capture_default_str();
    return [args, fx, bf, cy, pt]() -> int {
        if (fx->parsed()) return cmd_fixpoints(*args);
        if (bf->parsed()) return cmd_bifurcations(*args);
        if (cy->parsed()) return cmd_cycles(*args);
        if (pt->parsed()) return cmd_portrait(*args);
        return kExitBadInput;
    };
}

}  // namespace snake
