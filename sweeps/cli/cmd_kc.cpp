// snakesweep kc: the critical rod constant k_c(start) and k_c(cycle) of a train (see
// sweeps/critical_k.hpp), for one case or for every value of one parameter (--vary):
// text, --json, or a table (-o FILE.tsv) that scripts/plot_kc.py draws.
#include "engine/base/format.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/spec_options.hpp"
#include "sweeps/critical_k.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <memory>

namespace snake {

namespace {

struct KcArgs {
    SpecOptions spec;
    KcOptions kc;
    std::string vary, output;
    bool json = false, no_cycle = false;
};

std::string num(double v) { return std::isfinite(v) ? exact(v) : std::string("null"); }

std::string bracket_json(const KcBracket& b) {
    return "{\"value\": " + num(b.found() ? b.value() : NAN) + ", \"below\": " + num(b.below) + ", \"above\": " +
           num(b.above) + ", \"trials\": " + std::to_string(b.trials) + ", \"simulated_s\": " + num(b.simulated) +
           ", \"note\": " + (b.found() ? std::string("null") : json_string(b.note)) + "}";
}

std::string bracket_text(const KcBracket& b) {
    if (!b.found()) return "not found: " + b.note;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.4f in (%s, %s]", b.value(), exact(b.below).c_str(), exact(b.above).c_str());
    return buf;
}

int run_kc(const KcArgs& args) {
    SimSpec base;
    VariedCases cases;
    try {
        for (const char* refused : {"k", "duration", "transient"})
            if (args.spec.values.count(refused))
                throw CLI::ValidationError("--" + std::string(refused),
                                           std::string(refused) == "k"
                                               ? "k is what kc searches (use --k-lo and --k-hi)"
                                               : "a kc trial's length is --trial, --settle and --window");
        apply_spec_options(args.spec, base);
        cases = varied_cases(base, args.vary, "k");
    } catch (const CLI::ValidationError& e) {
        std::fprintf(stderr, "snakesweep kc: error: %s\n", e.what());
        return kExitBadInput;
    }
    if (!args.output.empty())
        if (const std::string why = out::output_problem(args.output, {}); !why.empty()) {
            std::fprintf(stderr, "snakesweep kc: error: %s\n", why.c_str());
            return kExitBadInput;
        }
    std::vector<KcResult> results;
    try {
        KcOptions o = args.kc;
        o.cycle = !args.no_cycle;
        results = find_kc(cases.specs, o);
    } catch (const InvalidSpec& e) {
        std::fprintf(stderr, "snakesweep kc: error: %s\n", e.what());
        return kExitBadInput;
    }
    const KcCriterion& c = args.kc.criterion;
    if (!args.output.empty()) {
        std::ostringstream f;
        const KcOptions& o = args.kc;
        f << "# " << command_line("snakesweep kc", args.spec) << " --k-lo " << exact(o.k_lo) << " --k-hi " << exact(o.k_hi)
          << " --tol " << exact(o.tol) << " --step " << exact(o.cycle_step) << " --trial " << exact(c.trial) << " --settle "
          << exact(c.settle) << " --window " << exact(c.window) << " --moving-omega " << exact(c.moving_omega) << " --horizon "
          << exact(c.horizon) << " --hold " << exact(c.hold) << (args.no_cycle ? " --no-cycle" : "") << (args.vary.empty() ? "" : " --vary " + args.vary)
          << "\n# moving: mean |omega| over the last " << exact(c.window) << " s above " << exact(c.moving_omega)
          << " rad/s; from rest: still above it " << exact(c.horizon)
          << " s later at the trend from the window before; continuation: at least " << exact(c.hold)
          << " of the window before; start trials " << exact(c.trial)
          << " s from rest; continuation steps of " << exact(args.kc.cycle_step) << " N, " << exact(c.settle) << " s each\n";
        f << cases.name() << "\tstart_below\tstart_above\tcycle_below\tcycle_above\tstart_trials\tcycle_trials\n";
        for (std::size_t i = 0; i < results.size(); ++i)
            f << cases.value_text(i) << "\t" << num(results[i].start.below) << "\t" << num(results[i].start.above) << "\t"
              << num(results[i].cycle.below) << "\t" << num(results[i].cycle.above) << "\t" << results[i].start.trials
              << "\t" << results[i].cycle.trials << "\n";
        if (const std::string why = out::write_text_file(args.output, f.str(), {}); !why.empty()) {
            std::fprintf(stderr, "snakesweep kc: error: %s\n", why.c_str());
            return 1;
        }
    }
    if (args.json) {
        std::printf("[");
        for (std::size_t i = 0; i < results.size(); ++i) {
            std::printf("%s\n {", i ? "," : "");
            if (cases.parameter) std::printf("\"%s\": %s, ", cases.parameter->name, cases.value_text(i).c_str());
            std::printf("\"start\": %s,\n  \"cycle\": %s,\n", bracket_json(results[i].start).c_str(),
                        bracket_json(results[i].cycle).c_str());
            std::printf("  \"criterion\": {\"moving_omega\": %s, \"horizon_s\": %s, \"hold\": %s, \"window_s\": %s, \"trial_s\": %s, \"settle_s\": %s, "
                        "\"cycle_step\": %s, \"tol\": %s}}",
                        exact(c.moving_omega).c_str(), exact(c.horizon).c_str(), exact(c.hold).c_str(), exact(c.window).c_str(),
                        exact(c.trial).c_str(),
                        exact(c.settle).c_str(), exact(args.kc.cycle_step).c_str(), exact(args.kc.tol).c_str());
        }
        std::printf("\n]\n");
        return 0;
    }
    std::printf("moving: mean |omega| of all wheels over the last %s s above %s rad/s; from rest: still above it %s s "
                "later at its trend from the %s s before; continuation: at least %s of the %s s before\n",
                exact(c.window).c_str(), exact(c.moving_omega).c_str(), exact(c.horizon).c_str(), exact(c.window).c_str(),
                exact(c.hold).c_str(), exact(c.window).c_str());
    for (std::size_t i = 0; i < results.size(); ++i) {
        const KcResult& r = results[i];
        if (cases.parameter) std::printf("%s = %s\n", cases.parameter->name, cases.value_text(i).c_str());
        std::printf("  k_c(start)  %s   (runs from rest, %d trials of %s s)\n", bracket_text(r.start).c_str(),
                    r.start.trials, exact(c.trial).c_str());
        std::printf("  k_c(cycle)  %s   (continuation down in steps of %s N, %s s each, then bisection; %d trials)\n",
                    bracket_text(r.cycle).c_str(), exact(args.kc.cycle_step).c_str(), exact(c.settle).c_str(),
                    r.cycle.trials);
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
    return [args]() -> int { return run_kc(*args); };
}

}  // namespace snake
