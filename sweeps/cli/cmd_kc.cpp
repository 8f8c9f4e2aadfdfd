// snakesweep kc: the critical rod constant k_c(start) and k_c(cycle) of a train (see
// sweeps/studies/critical_k.hpp), for one case or for every value of one parameter (--vary):
// text, --json, or a table (-o FILE.tsv) that scripts/plot_kc.py draws.
#include "engine/base/format.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/command_record.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/spec_options.hpp"
#include "sweeps/studies/critical_k.hpp"

#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct KcArgs {
    SpecOptions spec;
    KcOptions kc;
    std::string vary, output;
    bool json = false, no_cycle = false, force = false;
};

VariedCases kc_cases(const KcArgs& args) {
    for (const char* refused : {"k", "duration", "transient", "early_stop"})
        if (args.spec.values.count(refused))
            bad_input(flag_name(refused) + ": " +
                      (std::string(refused) == "k" ? "k is what kc searches (use --k-lo and --k-hi)"
                                                   : "a kc trial's length is --trial, --settle and --window (no early stop)"));
    SimSpec base;
    apply_spec_options(args.spec, base);
    return varied_cases(base, args.vary, "k");
}

std::string tsv(const std::vector<KcResult>& results, const VariedCases& cases, const KcOptions& o,
                const std::string& command_line) {
    const KcCriterion& c = o.criterion;
    std::string t = "# " + command_line + "\n# " + criterion_text(o) + "; start trials " + exact(c.trial) +
                    " s from rest; continuation steps of " + exact(o.cycle_step) + " N, " + exact(c.settle) + " s each\n" +
                    "# the brackets (below, above] of k_c in N, to the digits that resolve each bracket\n";
    t += cases.name() + "\tstart_below\tstart_above\tcycle_below\tcycle_above\tstart_trials\tcycle_trials\n";
    for (std::size_t i = 0; i < results.size(); ++i) t += cases.value_text(i) + "\t" + tsv_columns(results[i]) + "\n";
    return t;
}

std::string json(const std::vector<KcResult>& results, const VariedCases& cases, const KcOptions& o) {
    std::string t = "[";
    for (std::size_t i = 0; i < results.size(); ++i) {
        t += i ? ",\n {" : "\n {";
        if (cases.parameter) t += json_string(cases.parameter->name) + ": " + cases.value_text(i) + ", ";
        t += "\"start\": " + to_json(results[i].start) + ",\n  \"cycle\": " + to_json(results[i].cycle) +
             ",\n  \"criterion\": " + criterion_json(o) + "}";
    }
    return t + "\n]\n";
}

int run_kc(const KcArgs& args, const std::string& command_line) {
    const VariedCases cases = kc_cases(args);
    if (!args.output.empty()) out::check_new_output(args.output, {}, args.force);
    KcOptions o = args.kc;
    o.cycle = !args.no_cycle;
    const std::vector<KcResult> results = find_kc(cases.specs, o);
    if (!args.output.empty()) {
        out::OutputFile file(args.output, {});
        file.stream() << tsv(results, cases, args.kc, command_line);
        file.commit();
    }
    if (args.json) {
        std::printf("%s", json(results, cases, args.kc).c_str());
        return 0;
    }
    std::printf("%s\n", criterion_text(args.kc).c_str());
    for (std::size_t i = 0; i < results.size(); ++i) {
        if (cases.parameter) std::printf("%s = %s\n", cases.parameter->name, cases.value_text(i).c_str());
        std::printf("%s", to_text(results[i], args.kc).c_str());
    }
    return 0;
}

}  // namespace

CommandRunner add_kc_command(CLI::App& app) {
    auto args = std::make_shared<KcArgs>();
    CLI::App* cmd = app.add_subcommand("kc", "the critical rod constant k_c(start) and k_c(cycle) of a train");
    cmd->footer("Example: snakesweep kc --cars 5 --a 1 --tol 0.005 --json\n"
                "         snakesweep kc --a 1 --vary cars=1,2,3,4,5,6,7,8 -o kc_cars.tsv   (then scripts/plot_kc.py)");
    add_spec_options(*cmd, args->spec);
    KcOptions& o = args->kc;
    cmd->add_option("--k-lo", o.k_lo, "lower end of the search [N]")->capture_default_str();
    cmd->add_option("--k-hi", o.k_hi, "upper end of the search [N]")->capture_default_str();
    cmd->add_option("--tol", o.tol, "width of the final brackets [N]")->capture_default_str();
    cmd->add_option("--step", o.cycle_step, "continuation step down in k [N]")->capture_default_str();
    cmd->add_option("--trial", o.criterion.trial, "length of a start trial from rest [s]")->capture_default_str();
    cmd->add_option("--settle", o.criterion.settle, "time at each k of the continuation [s]")->capture_default_str();
    cmd->add_option("--window", o.criterion.window, "the end of a trial that is averaged [s]")->capture_default_str();
    cmd->add_option("--moving-omega", o.criterion.moving_omega, "mean |omega| above this: moving [rad/s]")
        ->capture_default_str();
    cmd->add_option("--horizon", o.criterion.horizon,
                    "start trials: ... and still above it this long after the trial, extrapolated at its trend "
                    "from the window before (not coasting to rest) [s]")
        ->capture_default_str();
    cmd->add_option("--hold", o.criterion.hold,
                    "continuation: ... and at least this share of the window before (a limit cycle, not a slow decay)")
        ->capture_default_str();
    cmd->add_option("--threads", o.threads, "threads (default: all cores)");
    cmd->add_option("--vary", args->vary, "one k_c per value of a parameter")->type_name("NAME=V1,V2,...");
    cmd->add_flag("--no-cycle", args->no_cycle, "k_c(start) only (no continuation)");
    cmd->add_flag("--json", args->json, "JSON: an array with one object per case");
    cmd->add_option("-o,--output", args->output, "also write a table (TSV)")->type_name("FILE.tsv");
    cmd->add_flag("--force", args->force, "overwrite an existing -o file");
    return [args, cmd]() { return run_kc(*args, recorded_command_line(*cmd)); };
}

}  // namespace snake
