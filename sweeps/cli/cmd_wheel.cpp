// snakesweep wheel fixpoints|bifurcations|cycles|portrait|curves: the isolated wheel (paper Eq. 3).
#include "engine/wheel/curves.hpp"
#include "engine/wheel/diagram.hpp"
#include "engine/wheel/fixpoints.hpp"
#include "engine/wheel/report.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

namespace snake {

namespace {

using namespace snake::wheel;

struct WheelArgs {
    Params p;
    std::string output;
    DiagramOptions d;
    CurveOptions c;
    std::string a_range = "0.6:2";
    bool json = false, force = false;
};

void add_params(CLI::App* c, WheelArgs& a) {
    c->add_option("--a", a.p.a, "neuron gain a")->capture_default_str()->check(CLI::Range(0.0, 100.0));
    c->add_option("--k", a.p.k, "rod spring constant k")->capture_default_str()->check(CLI::Range(0.0, 1e6));
    c->add_option("--tau", a.p.tau, "membrane time constant")->capture_default_str()->check(CLI::Range(1e-9, 1e3));
    c->add_option("--I", a.p.I, "moment of inertia I")->capture_default_str()->check(CLI::PositiveNumber);
    c->add_option("--f", a.p.f, "friction f")->capture_default_str()->check(CLI::NonNegativeNumber);
}

int cmd_fixpoints(const WheelArgs& a) {
    std::printf("%s%s", params_text(a.p).c_str(), fixpoints_text(a.p, fixpoints(a.p)).c_str());
    return 0;
}

int cmd_cycles(const WheelArgs& a) {
    std::printf("%s", params_text(a.p).c_str());
    const auto cs = stable_cycles(a.p, a.d.omega0);
    if (cs.empty()) std::printf("no stable cycle found at k = %g (from a rotating start and, for a > 1, around pi/2)\n", a.p.k);
    for (const Cycle& c : cs) std::printf("%s", to_text(c).c_str());
    return 0;
}

int cmd_bifurcations(const WheelArgs& a) {
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<out::OutputFile> file;  // refused (exit 2) before anything is computed
    if (!a.output.empty()) out::check_new_output(a.output, {}, a.force);
    if (!a.output.empty()) file = std::make_unique<out::OutputFile>(a.output, std::vector<std::string>{});
    const Diagram d = bifurcation_diagram(a.p, a.d);
    std::printf("%s%s", params_text(a.p).c_str(), to_text(d, a.p).c_str());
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
    out::check_new_output(a.output, {}, a.force);
    out::OutputFile file(a.output, {});
    const int curves = write_portrait_csv(file.stream(), a.p, a.d.omega0);
    file.commit();
    std::printf("portrait: %d curves -> %s\n", curves, a.output.c_str());
    return 0;
}

int cmd_curves(WheelArgs& a) {
    double from = 0, to = 0;
    char tail = 0;
    if (std::sscanf(a.a_range.c_str(), "%lf:%lf%c", &from, &to, &tail) != 2 || !(from > 0) || !(to > from) || to > 100)
        bad_input("--a: expected FROM:TO with 0 < FROM < TO <= 100, got '" + a.a_range + "'");
    a.c.a_from = from;
    a.c.a_to = to;
    std::unique_ptr<out::OutputFile> file;  // refused (exit 2) before anything is computed
    if (!a.output.empty()) out::check_new_output(a.output, {}, a.force);
    if (!a.output.empty()) file = std::make_unique<out::OutputFile>(a.output, std::vector<std::string>{});
    const CurveSet s = wheel_curves(a.p, a.c);
    if (file) {
        file->stream() << to_csv(s);
        file->commit();
    }
    std::printf("%s", (a.json ? to_json(s) : to_text(s)).c_str());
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
    CLI::App* cv = cmd->add_subcommand("curves", "the (a, k) plane: HB, pitchfork, het, SHE, HE and SNC curves by continuation in a");
    cv->footer("Example: snakesweep wheel curves --a 0.6:2 --json   (then scripts/plot_wheel.py curves)");
    cv->add_option("--a", args->a_range, "a range FROM:TO")->capture_default_str()->type_name("FROM:TO");
    // k within the parameter table's range (engine/parameters.cpp): --k-max 1e308 overflowed the
    // search and never ended
    cv->add_option("--k-max", args->c.k_max, "upper end of k searched (at most 1e6, k's range)")
        ->capture_default_str()
        ->check(CLI::Range(1e-6, 1e6));
    cv->add_option("--da", args->c.da, "step in a")->capture_default_str()->check(CLI::Range(1e-4, 1.0));
    cv->add_option("--tau", args->p.tau, "membrane time constant")->capture_default_str()->check(CLI::Range(1e-9, 1e3));
    cv->add_option("--I", args->p.I, "moment of inertia I")->capture_default_str()->check(CLI::PositiveNumber);
    cv->add_option("--f", args->p.f, "friction f")->capture_default_str()->check(CLI::NonNegativeNumber);
    cv->add_flag("--json", args->json, "one JSON object: curves, points, regions");
    cv->add_option("-o,--output", args->output, "the curves as CSV (kind, name, a, k, note)")->type_name("FILE.csv");
    cv->add_flag("--force", args->force, "overwrite an existing -o file");
    fx->footer("Example: snakesweep wheel fixpoints --a 1.5 --k 2");
    bf->footer("Example: snakesweep wheel bifurcations --a 1.5 -o diag.csv");
    cy->footer("Example: snakesweep wheel cycles --a 0.95 --k 15");
    pt->footer("Example: snakesweep wheel portrait --a 0.95 --k 15 -o portrait.csv   (then scripts/plot_wheel.py portrait)");
    for (CLI::App* c : {fx, bf, cy, pt}) add_params(c, *args);
    bf->add_option("--k-min", args->d.k_lo, "lower end of k searched")->capture_default_str()->check(CLI::Range(0.0, 1e6));
    bf->add_option("--k-max", args->d.k_hi, "upper end of k searched (at most 1e6, k's range)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1e6));
    bf->add_option("--k-start", args->d.k_start, "k of the rotating cycle the continuation starts from (default: 1.3 x the "
                                               "largest critical k)")
        ->check(CLI::Range(0.0, 1e6));
    bf->add_option("--max-points", args->d.max_points, "continuation points per branch")->capture_default_str();
    bf->add_option("-o,--output", args->output, "bifurcation diagram (CSV)")->type_name("FILE.csv");
    pt->add_option("-o,--output", args->output, "portrait (CSV: curve, kind, t, x, phi, omega)")->type_name("FILE.csv");
    for (CLI::App* sub : {bf, pt}) sub->add_flag("--force", args->force, "overwrite an existing -o file");
    for (CLI::App* c : {bf, cy, pt}) c->add_option("--omega0", args->d.omega0, "initial omega of the rotating start")->capture_default_str();
    return [args, fx, bf, cy, pt, cv]() -> int {
        if (cv->parsed()) return cmd_curves(*args);
        if (fx->parsed()) return cmd_fixpoints(*args);
        if (bf->parsed()) return cmd_bifurcations(*args);
        if (cy->parsed()) return cmd_cycles(*args);
        if (pt->parsed()) return cmd_portrait(*args);
        return kExitBadInput;
    };
}

}  // namespace snake
