// snakesweep continuation: one parameter (slope, k or a) ramped slowly while the train runs,
// there and back (sweeps/studies/continuation.hpp), for one case or for every value of another
// parameter (--vary): text, --json, or a table (-o FILE.tsv) that
// scripts/plot_continuation.py draws.
#include "base/format.hpp"
#include "base/json.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/command_record.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/spec_options.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/studies/continuation.hpp"
#include "sweeps/file/run_to_h5.hpp"

#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct ContinuationArgs {
    std::string config;  ///< a TOML config with [continuation] (then no spec flags)
    SpecOptions spec;
    ContinuationSpec c;
    bool one_way = false, json = false, force = false;
    std::string vary, output;
    std::string record_h5;  ///< --record-h5: the recorded end of every case
    int threads = 0;
};

// The cases of a config with [continuation]: every run of its grid; named by the swept
// parameter if there is one, else by run id.
VariedCases config_cases(const SweepConfig& config) {
    VariedCases cases;
    const std::vector<std::string> swept = config.swept();
    if (swept.size() == 1) cases.parameter = find_parameter(swept[0]);
    for (std::size_t id = 0; id < config.run_count(); ++id) {
        cases.specs.push_back(config.run_spec(id));
        cases.values.push_back(cases.parameter ? config.swept_values(id)[0] : static_cast<double>(id));
    }
    return cases;
}

/// The cases and the ramp, from the config or the flags; the outputs checked.
VariedCases prepare(const ContinuationArgs& args, ContinuationSpec& c) {
    VariedCases cases;
    if (!args.config.empty()) {
        if (!args.spec.values.empty() || !args.spec.car_lists.empty() || !args.spec.walls.empty() ||
            !args.spec.boxes.empty() || !args.spec.ramps.empty() || !args.vary.empty())
            bad_input("config: a config gives the train and the cases; no spec flags or --vary with it");
        const SweepConfig config = load_config(args.config);
        if (!config.has_continuation) bad_input("config: " + args.config + " has no [continuation] table (a sweep: snakesweep run)");
        c = config.continuation;
        cases = config_cases(config);
    } else {
        for (const char* refused : {"duration", "transient", "early_stop"})
            if (args.spec.values.count(refused))
                bad_input(flag_name(refused) + ": the run's length is --warmup, --settle and the values (no early stop)");
        if (args.spec.values.count(c.parameter))
            bad_input("--" + c.parameter + ": " + c.parameter + " is what the continuation ramps (--from, --to)");
        SimSpec base;
        apply_spec_options(args.spec, base);
        cases = varied_cases(base, args.vary, c.parameter);
    }
    if (!args.output.empty()) out::check_new_output(args.output, {args.config}, args.force, {args.record_h5});
    if ((c.record > 0) != !args.record_h5.empty()) bad_input("--record: --record S and --record-h5 FILE.h5 go together");
    if (!args.record_h5.empty()) {
        try {
            out::check_new_output(args.record_h5, {args.config}, args.force, {args.output});
        } catch (const out::OutputRefused& e) {
            bad_input(std::string("--record-h5: ") + e.what());
        }
    }
    return cases;
}

/// One run per case: the recorded end, with the ramp that led there as an attribute.
void write_recorded(const ContinuationArgs& args, const ContinuationSpec& c, const VariedCases& cases,
                    const std::vector<std::vector<ContinuationPoint>>& results, const std::vector<ContinuationRun>& recorded,
                    const std::string& command_line) {
    std::vector<out::RunData> runs;
    std::vector<out::Row> rows;
    for (std::size_t i = 0; i < recorded.size(); ++i) {
        const auto id = static_cast<std::int64_t>(i);
        runs.push_back(to_run_data(id, recorded[i].spec, recorded[i].record));
        runs.back().attrs["continuation"] = "reached by continuation: " + ramp_flags(c) + "; " + cases.name() + " = " +
                                            cases.value_text(i) + "; recorded " + exact(c.record) + " s at " + c.parameter +
                                            " = " + exact(results[i].back().value);
        rows.push_back(to_summary_row(id, recorded[i].spec, recorded[i].record));
    }
    write_whole_file(args.record_h5, command_line, runs, rows, {args.config, args.output});
}

std::string tsv(const ContinuationSpec& c, const VariedCases& cases, const std::vector<std::vector<ContinuationPoint>>& results,
                const std::string& command_line) {
    std::string t = "# " + command_line + "\n# warm-up " + exact(c.warmup) + " s from rest at the first value, then " +
                    exact(c.settle) + " s at each value; means over its last " + exact(c.window) + " s\n";
    // The columns' units (from the parameter table; "1" dimensionless), for the figure script.
    const auto units = [](const std::string& name) {
        const ParamInfo* p = find_parameter(name);
        return name + " " + (p == nullptr ? std::string("-") : *p->units ? std::string(p->units) : std::string("1"));
    };
    t += "# units: " + units(cases.name()) + ", " + units(c.parameter) +
         ", time s, mean_abs_omega rad/s, v_slope m/s, speed m/s\n";
    t += cases.name() + "\t" + c.parameter + "\tleg\ttime\tmean_abs_omega\tv_slope\tspeed\tdiverged\n";
    for (std::size_t i = 0; i < results.size(); ++i)
        for (const ContinuationPoint& p : results[i]) t += cases.value_text(i) + "\t" + tsv_columns(p) + "\n";
    return t;
}

std::string json(const ContinuationSpec& c, const VariedCases& cases, const std::vector<std::vector<ContinuationPoint>>& results) {
    JsonArray a;
    for (std::size_t i = 0; i < results.size(); ++i) {
        JsonArray points;
        for (const ContinuationPoint& p : results[i]) points.add(Json::raw(to_json(p)));
        a.add(JsonObject()
                  .add(cases.name(), Json::raw(cases.value_text(i)))
                  .add("parameter", c.parameter)
                  .add("points", Json::raw(points.str(2))));
    }
    return a.str(1) + "\n";
}

int run_continuation(const ContinuationArgs& args, const std::string& command_line) {
    ContinuationSpec c = args.c;
    c.there_and_back = !args.one_way;
    const VariedCases cases = prepare(args, c);
    std::vector<ContinuationRun> recorded;
    const auto results = run_continuations(cases.specs, c, args.threads, &recorded);
    if (!recorded.empty()) write_recorded(args, c, cases, results, recorded, command_line);
    if (!args.output.empty()) {
        out::OutputFile file(args.output, {args.config});
        file.stream() << tsv(c, cases, results, command_line);
        file.commit();
    }
    if (args.json) {
        std::printf("%s", json(c, cases, results).c_str());
        return 0;
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
        if (cases.parameter) std::printf("%s = %s\n", cases.name().c_str(), cases.value_text(i).c_str());
        std::printf("%s", continuation_text_header(c.parameter).c_str());
        for (const ContinuationPoint& p : results[i]) std::printf("%s", to_text(p).c_str());
    }
    return 0;
}

}  // namespace

CommandRunner add_continuation_command(CLI::App& app) {
    auto args = std::make_shared<ContinuationArgs>();
    CLI::App* cmd = app.add_subcommand("continuation", "ramp slope, k or a slowly while the train runs, there and back");
    cmd->footer("Example: snakesweep continuation --cars 5 --a 1 --parameter slope --from 0 --to 0.1 --step 0.01 \\\n"
                "             --vary k=2,1.2,0.2 -o profile.tsv\n"
                "         (the paper's velocity profile; then scripts/plot_continuation.py profile.tsv -o profile.png)");
    cmd->add_option("config", args->config, "a config with a [continuation] table (instead of the flags)")
        ->type_name("CONFIG.toml");
    add_spec_options(*cmd, args->spec);
    ContinuationSpec& c = args->c;
    cmd->add_option("--parameter", c.parameter, "what is ramped: slope, k or a")->capture_default_str();
    cmd->add_option("--from", c.start, "first value")->capture_default_str();
    cmd->add_option("--to", c.stop, "last value of the way out")->capture_default_str();
    cmd->add_option("--step", c.step, "step between values (> 0)")->capture_default_str();
    cmd->add_flag("--one-way", args->one_way, "do not come back from --to to --from");
    cmd->add_option("--warmup", c.warmup, "s at the first value, from rest")->capture_default_str();
    cmd->add_option("--settle", c.settle, "s at each later value")->capture_default_str();
    cmd->add_option("--window", c.window, "s at the end of each value that are averaged")->capture_default_str();
    cmd->add_option("--record", c.record, "s kept at the last value after the ramp and recorded (with --record-h5)")
        ->capture_default_str();
    cmd->add_option("--record-h5", args->record_h5,
                    "write the recorded end of every case as a run (omega(t), poses, ...; classify and plot it)")
        ->type_name("FILE.h5");
    cmd->add_flag("--force", args->force, "overwrite existing outputs (-o, --record-h5)");
    cmd->add_option("--vary", args->vary, "one continuation per value of another parameter")->type_name("NAME=V1,V2,...");
    cmd->add_option("--threads", args->threads, "threads (default: all cores)");
    cmd->add_flag("--json", args->json, "JSON: one object per case with its points");
    cmd->add_option("-o,--output", args->output, "also write a table (TSV)")->type_name("FILE.tsv");
    return [args, cmd]() { return run_continuation(*args, recorded_command_line(*cmd)); };
}

}  // namespace snake
