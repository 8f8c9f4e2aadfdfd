// snakesweep kc: the critical rod constant k_c(start) and k_c(cycle) of a train (see
// sweeps/studies/critical_k.hpp), for one case or for every value of one parameter (--vary):
// text, --json, or a table (-o FILE.tsv) that scripts/plot_kc.py draws; --check FILE judges
// the cases of an expectations file (sweeps/run/kc_check.hpp), --write-expect writes one.
#include "base/format.hpp"
#include "base/json.hpp"
#include "base/suggest.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/command_record.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/spec_options.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/studies/critical_k.hpp"
#include "sweeps/run/kc_check.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct KcArgs {
    SpecOptions spec;
    KcOptions kc;
    std::string vary, output;
    bool json = false, no_cycle = false, force = false, quiet = false;
    std::string check, only, junit, write_expect;
    double margin = 0.02;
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

/// The units of a case's numbers, by key: the varied parameter's ("1": a pure number), then
/// the brackets' and the criterion's (add_kc_units).
std::string units_json(const VariedCases& cases) {
    JsonObject u;
    if (cases.parameter) u.add(cases.parameter->name, *cases.parameter->units ? cases.parameter->units : "1");
    add_kc_units(u);
    return u.str();
}

std::string json(const std::vector<KcResult>& results, const VariedCases& cases, const KcOptions& o) {
    JsonArray a;
    for (std::size_t i = 0; i < results.size(); ++i) {
        JsonObject row;
        if (cases.parameter) row.add(cases.parameter->name, Json::raw(cases.value_text(i)));
        a.add(row.add("start", Json::raw(to_json(results[i].start)))
                  .add("cycle", Json::raw(to_json(results[i].cycle)))
                  .add("criterion", Json::raw(criterion_json(o)))
                  .add("units", Json::raw(units_json(cases))));
    }
    return a.str(1) + "\n";
}

/// kc --check FILE: every case (or --only's), one line each; 0 all hold, 1 a case fails.
int run_check(const KcArgs& args) {
    std::vector<KcExpectCase> cases;
    try {
        cases = load_kc_expectations(args.check);
    } catch (const ConfigError& e) {
        bad_input(e.what());
    }
    if (!args.only.empty()) {
        std::vector<KcExpectCase> one;
        std::vector<std::string> names;
        for (KcExpectCase& c : cases) {
            names.push_back(c.name);
            if (c.name == args.only) one.push_back(std::move(c));
        }
        if (one.empty()) bad_input("--only: " + args.check + " has no case '" + args.only + "'; " + did_you_mean(args.only, names));
        cases = std::move(one);
    }
    if (!args.junit.empty()) out::check_new_output(args.junit, {args.check}, args.force);
    const KcCheckReport report = run_kc_check(cases, args.kc.threads, args.check);
    if (!args.junit.empty()) {
        out::OutputFile file(args.junit, {args.check});
        file.stream() << to_junit(report);
        file.commit();
    }
    if (args.json) {
        std::printf("%s", to_json(report).c_str());
    } else {
        for (const KcCaseCheck& c : report.cases) std::printf("%s\n", to_text(c).c_str());
        std::printf("kc --check: %zu of %zu cases hold (%s, %.1f s)\n", report.cases.size() - report.failed(), report.cases.size(),
                    terminal_text(args.check).c_str(), report.seconds);
    }
    return report.failed() ? 1 : 0;
}

/// The cases of --write-expect: the flags given, and the varied value.
std::vector<KcExpectWrite> to_write(const KcArgs& args, const VariedCases& cases, const KcOptions& o,
                                    const std::vector<KcResult>& results) {
    if (!args.spec.walls.empty() || !args.spec.boxes.empty() || !args.spec.ramps.empty())
        bad_input("--write-expect: an expectations file holds no walls, boxes or ramps");
    std::vector<KcExpectWrite> out;
    for (std::size_t i = 0; i < results.size(); ++i) {
        KcExpectWrite w;
        w.preset = args.spec.preset;
        for (const auto& [k, v] : args.spec.values) w.keys.emplace_back(k, v);
        if (cases.parameter) {
            w.keys.emplace_back(cases.parameter->name, cases.values[i]);
            w.name = std::string(cases.parameter->name) + " = " + cases.value_text(i);
        } else {
            w.name = "kc";
        }
        for (const auto& [field, values] : args.spec.car_lists) w.car_lists.push_back(CarList{field, values});
        w.options = o;
        w.result = results[i];
        out.push_back(std::move(w));
    }
    return out;
}

int run_kc(const KcArgs& args, const std::string& command_line) {
    if (!args.check.empty()) return run_check(args);
    for (const auto& [flag, given] : {std::pair{"--only", !args.only.empty()}, {"--junit", !args.junit.empty()}})
        if (given) bad_input(std::string(flag) + " goes with --check FILE");
    const VariedCases cases = kc_cases(args);
    if (!args.output.empty()) out::check_new_output(args.output, {}, args.force);
    if (!args.write_expect.empty()) {
        if (!(args.margin >= 0 && args.margin < 1)) bad_input("--margin: expected a fraction >= 0 and < 1, got " + exact(args.margin));
        out::check_new_output(args.write_expect, {}, args.force);
        if (args.write_expect == args.output) bad_input("--write-expect and -o name one file: " + args.output);
    }
    KcOptions o = args.kc;
    o.cycle = !args.no_cycle;
    const auto t0 = std::chrono::steady_clock::now();
    KcProgressCallback progress;
    double last = -1e9;  // s: when the last line was printed
    if (!args.quiet)  // as run does: where it stands on standard error (a failed write is ignored)
        progress = [&](const KcProgress& p) {
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            // every bisection round; the continuation's many short steps at most every 5 s
            if (p.phase == KcProgress::Phase::continuation && p.round > 1 && s - last < 5) return;
            last = s;
            std::fprintf(stderr, "snakesweep kc: %s (%.0f s)\n", to_text(p, o).c_str(), s);
        };
    const std::vector<KcResult> results = find_kc(cases.specs, o, progress);
    if (!args.write_expect.empty()) {
        out::OutputFile file(args.write_expect, {});
        file.stream() << expectations_text(to_write(args, cases, o, results), args.margin, command_line);
        file.commit();
    }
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
                "         snakesweep kc --check sweeps/examples/kc_expect.toml --junit kc.xml   (a regression test)\n"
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
    cmd->add_flag("--json", args->json, "JSON: an array with one object per case, with the units of its numbers");
    cmd->add_flag("-q,--quiet", args->quiet, "no progress on standard error");
    cmd->add_option("-o,--output", args->output, "also write a table (TSV)")->type_name("FILE.tsv");
    cmd->add_flag("--force", args->force, "overwrite an existing -o, --junit or --write-expect file");
    cmd->add_option("--check", args->check,
                    "run every case of an expectations file and judge it (docs/kc.md, \"k_c as a regression test\"); "
                    "exit 0 when all hold, 1 when a case fails, 2 for bad input")
        ->type_name("FILE.toml");
    cmd->add_option("--only", args->only, "with --check: only the case of this name")->type_name("NAME");
    cmd->add_option("--junit", args->junit, "with --check: also write a JUnit XML report")->type_name("FILE.xml");
    cmd->add_option("--write-expect", args->write_expect,
                    "write today's results as an expectations file for --check (brackets widened by --margin)")
        ->type_name("FILE.toml");
    cmd->add_option("--margin", args->margin, "--write-expect: widen each bracket by this fraction of its value")
        ->capture_default_str();
    return [args, cmd]() { return run_kc(*args, recorded_command_line(*cmd)); };
}

}  // namespace snake
