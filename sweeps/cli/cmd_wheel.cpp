// snakesweep wheel fixpoints|bifurcations|cycles|portrait: the isolated wheel (paper Eq. 3).
#include "engine/wheel/diagram.hpp"
#include "engine/wheel/fixpoints.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace snake {

namespace {

using namespace snake::wheel;

struct WheelArgs {
    Params p;
    std::string output;
    DiagramOptions d;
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

int cmd_cycles(const WheelArgs& a) {
    print_params(a.p);
    const auto cs = stable_cycles(a.p, a.d.omega0);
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
    std::unique_ptr<out::OutputFile> file;  // refused (exit 2) before anything is computed
    if (!a.output.empty()) file = std::make_unique<out::OutputFile>(a.output, std::vector<std::string>{});
    const Diagram d = bifurcation_diagram(p, a.d);
    if (p.a > 1) std::printf("HB               k_H = %.10g (Hopf of the x = 0 fixpoint, closed form)\n", d.k_hopf);
    for (const FoundConnection& f : d.connections) {
        if (f.crossing.found)
            std::printf("%-16s k = %.10g (unstable manifold of the saddle at phi = %.6g reaches the saddle at %.6g)\n",
                        f.connection.name.c_str(), f.crossing.k, f.connection.from_phi, f.connection.target_phi);
        else
            std::printf("%-16s not found: %s\n", f.connection.name.c_str(), f.crossing.note.c_str());
    }
    if (!d.rotating_found) std::printf("SNC              no rotating cycle at k = %g to start from\n", d.k_start);
    for (const auto& [name, b] : d.branches) {
        if (name == "rotating") {
            for (double f : b.folds)
                std::printf("SNC              k = %.10g (saddle-node of rotating cycles: the stable locomotion cycle "
                            "ends below)\n",
                            f);
            double lo = d.k_start, hi = d.k_start;
            for (const Cycle& c : b.points) {
                lo = std::min(lo, c.k);
                hi = std::max(hi, c.k);
            }
            std::printf("                 rotating branch followed from k = %g over [%.6g, %.6g], %zu points; %s\n",
                        d.k_start, lo, hi, b.points.size(), b.end.c_str());
        } else {
            std::printf("                 librating branch from k = %g (born at HB): %zu points up to k = %.6g; %s\n",
                        d.k_hopf * 1.02, b.points.size(), b.points.back().k, b.end.c_str());
        }
    }
    if (file) {
        write_diagram_csv(file->stream(), d);
        file->commit();
        std::printf("diagram          %s\n", a.output.c_str());
    }
    std::printf("# %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
}

int cmd_portrait(const WheelArgs& a) {
    if (a.output.empty()) bad_input("portrait: -o FILE.csv is required");
    out::OutputFile file(a.output, {});
    const int curves = write_portrait_csv(file.stream(), a.p, a.d.omega0);
    file.commit();
    std::printf("portrait: %d curves -> %s\n", curves, a.output.c_str());
    return 0;
}

}  // namespace

CommandRunner add_wheel_command(CLI::App& app) {
    auto args = std::make_shared<WheelArgs>();
    CLI::App* cmd = app.add_subcommand("wheel", "the isolated wheel as a dynamical system (paper Eq. 3)");
    cmd->footer("Example: snakesweep wheel bifurcations --a 1.5 -o diag.csv\n"
                "         snakesweep wheel fixpoints --a 1.5 --k 2");
    cmd->require_subcommand(1);
    CLI::App* fx = cmd->add_subcommand("fixpoints", "fixpoints, eigenvalues and types at one k");
    CLI::App* bf = cmd->add_subcommand("bifurcations", "critical values in k and a bifurcation diagram");
    CLI::App* cy = cmd->add_subcommand("cycles", "stable limit cycles at one k: period, mean omega, Floquet multipliers");
    CLI::App* pt = cmd->add_subcommand("portrait", "trajectories, unstable manifolds and cycles, for the (phi, omega) plane");
    fx->footer("Example: snakesweep wheel fixpoints --a 1.5 --k 2");
    bf->footer("Example: snakesweep wheel bifurcations --a 1.5 -o diag.csv");
    cy->footer("Example: snakesweep wheel cycles --a 0.95 --k 15");
    pt->footer("Example: snakesweep wheel portrait --a 0.95 --k 15 -o portrait.csv   (then scripts/plot_wheel.py portrait)");
    for (CLI::App* c : {fx, bf, cy, pt}) add_params(c, *args);
    bf->add_option("--k-min", args->d.k_lo, "lower end of k searched")->capture_default_str();
    bf->add_option("--k-max", args->d.k_hi, "upper end of k searched")->capture_default_str();
    bf->add_option("--k-start", args->d.k_start, "k of the rotating cycle the continuation starts from (default: 1.3 x the "
                                               "largest critical k)");
    bf->add_option("--max-points", args->d.max_points, "continuation points per branch")->capture_default_str();
    bf->add_option("-o,--output", args->output, "bifurcation diagram (CSV)")->type_name("FILE.csv");
    pt->add_option("-o,--output", args->output, "portrait (CSV: curve, kind, t, x, phi, omega)")->type_name("FILE.csv");
    for (CLI::App* c : {bf, cy, pt}) c->add_option("--omega0", args->d.omega0, "initial omega of the rotating start")->capture_default_str();
    return [args, fx, bf, cy, pt]() -> int {
        if (fx->parsed()) return cmd_fixpoints(*args);
        if (bf->parsed()) return cmd_bifurcations(*args);
        if (cy->parsed()) return cmd_cycles(*args);
        if (pt->parsed()) return cmd_portrait(*args);
        return kExitBadInput;
    };
}

}  // namespace snake
