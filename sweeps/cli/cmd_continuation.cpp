// snakesweep continuation: one parameter (slope, k or a) ramped slowly while the train runs,
// there and back (sweeps/continuation.hpp), for one case or for every value of another
// parameter (--vary): text, --json, or a table (-o FILE.tsv) that
// scripts/plot_continuation.py draws.
#include "engine/base/format.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/spec_options.hpp"
#include "sweeps/config_toml.hpp"
#include "sweeps/continuation.hpp"
#include "sweeps/run_to_h5.hpp"

#include <cstdio>
#include <sstream>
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

int run_continuation(const ContinuationArgs& args) {
    ContinuationSpec c = args.c;
    c.there_and_back = !args.one_way;
    SimSpec base;
    VariedCases cases;
    try {
        if (!args.config.empty()) {
            if (!args.spec.values.empty() || !args.spec.car_lists.empty() || !args.spec.walls.empty() ||
                !args.spec.boxes.empty() || !args.spec.ramps.empty() || !args.vary.empty())
                throw CLI::ValidationError("config", "a config gives the train and the cases; no spec flags or --vary with it");
            SweepConfig config;
            try {
                config = load_config(args.config);
            } catch (const ConfigError& e) {
                std::fprintf(stderr, "snakesweep continuation: error: %s\n", e.what());
                return kExitBadInput;
            }
            if (!config.has_continuation)
                throw CLI::ValidationError("config", args.config + " has no [continuation] table (a sweep: snakesweep run)");
            c = config.continuation;
            cases = config_cases(config);
        } else {
            for (const char* refused : {"duration", "transient"})
                if (args.spec.values.count(refused))
                    throw CLI::ValidationError("--" + std::string(refused), "the run's length is --warmup, --settle and the values");
            if (args.spec.values.count(c.parameter))
                throw CLI::ValidationError("--" + c.parameter, c.parameter + " is what the continuation ramps (--from, --to)");
            apply_spec_options(args.spec, base);
            cases = varied_cases(base, args.vary, c.parameter);
        }
        if (!args.output.empty())
            if (const std::string why = out::output_problem(args.output, {args.config}); !why.empty()) throw CLI::ValidationError("-o", why);
        if ((c.record > 0) != !args.record_h5.empty())
            throw CLI::ValidationError("--record", "--record S and --record-h5 FILE.h5 go together");
        if (!args.record_h5.empty()) {
            if (const std::string why = out::output_problem(args.record_h5, {args.config, args.output}); !why.empty())
                throw CLI::ValidationError("--record-h5", why);
            if (out::file_exists(args.record_h5) && !args.force)
                throw CLI::ValidationError("--record-h5", args.record_h5 + " exists (use --force to overwrite)");
        }
    } catch (const CLI::ValidationError& e) {
        std::fprintf(stderr, "snakesweep continuation: error: %s\n", e.what());
        return kExitBadInput;
    }
    std::vector<std::vector<ContinuationPoint>> results;
    std::vector<ContinuationRun> recorded;
    try {
        results = run_continuations(cases.specs, c, args.threads, &recorded);
    } catch (const InvalidSpec& e) {
        std::fprintf(stderr, "snakesweep continuation: error: %s\n", e.what());
        return kExitBadInput;
    }
    const std::string case_name = cases.name();
    auto case_value = [&](std::size_t i) { return cases.value_text(i); };
    const std::string ramp_text = " --parameter " + c.parameter + " --from " + exact(c.start) + " --to " + exact(c.stop) +
                                  " --step " + exact(c.step) + " --warmup " + exact(c.warmup) + " --settle " +
                                  exact(c.settle) + " --window " + exact(c.window) + (c.there_and_back ? "" : " --one-way");
    if (!recorded.empty()) {
        // one run per case: the recorded end, with the ramp that led there as an attribute
        try {
            const std::string cli = command_line("snakesweep continuation", args.spec) + ramp_text + " --record " +
                                    exact(c.record) + (args.vary.empty() ? "" : " --vary " + args.vary);
            std::vector<out::RunData> runs;
            std::vector<out::Row> rows;
            for (std::size_t i = 0; i < recorded.size(); ++i) {
                const auto id = static_cast<std::int64_t>(i);
                runs.push_back(to_run_data(id, recorded[i].spec, recorded[i].record));
                runs.back().attrs["continuation"] = "reached by continuation:" + ramp_text + "; " + case_name + " = " +
                                                    case_value(i) + "; recorded " + exact(c.record) + " s at " +
                                                    c.parameter + " = " + exact(results[i].back().value);
                rows.push_back(to_summary_row(id, recorded[i].spec, recorded[i].record));
            }
            write_whole_file(args.record_h5, cli, runs, rows, {args.config, args.output});
        } catch (const std::exception& e) {
            std::fprintf(stderr, "snakesweep continuation: error: %s\n", e.what());
            return 1;
        }
    }
    if (!args.output.empty()) {
        std::ostringstream f;
        f << "# " << command_line("snakesweep continuation", args.spec) << ramp_text
          << (args.vary.empty() ? "" : " --vary " + args.vary)
          << (args.config.empty() ? "" : " (config " + args.config + ")") << "\n# warm-up "
          << exact(c.warmup) << " s from rest at the first value, then " << exact(c.settle)
          << " s at each value; means over its last " << exact(c.window) << " s\n";
        f << case_name << "\t" << c.parameter << "\tleg\ttime\tmean_abs_omega\tv_slope\tspeed\tdiverged\n";
        for (std::size_t i = 0; i < results.size(); ++i)
            for (const ContinuationPoint& p : results[i])
                f << case_value(i) << "\t" << exact(p.value) << "\t" << (p.leg ? "back" : "out") << "\t" << exact(p.time)
                  << "\t" << exact(p.mean_abs_omega) << "\t" << exact(p.v_slope) << "\t" << exact(p.speed) << "\t"
                  << (p.diverged ? 1 : 0) << "\n";
        if (const std::string why = out::write_text_file(args.output, f.str(), {args.config}); !why.empty()) {
            std::fprintf(stderr, "snakesweep continuation: error: %s\n", why.c_str());
            return 1;
        }
    }
    if (args.json) {
        std::printf("[");
        for (std::size_t i = 0; i < results.size(); ++i) {
            std::printf("%s\n {\"%s\": %s, \"parameter\": %s, \"points\": [", i ? "," : "", case_name.c_str(),
                        case_value(i).c_str(), json_string(c.parameter).c_str());
            for (std::size_t j = 0; j < results[i].size(); ++j) {
                const ContinuationPoint& p = results[i][j];
                std::printf("%s\n  {\"value\": %s, \"leg\": \"%s\", \"time\": %s, \"mean_abs_omega\": %s, \"v_slope\": %s, "
                            "\"speed\": %s, \"diverged\": %s}",
                            j ? "," : "", exact(p.value).c_str(), p.leg ? "back" : "out", exact(p.time).c_str(),
                            exact(p.mean_abs_omega).c_str(), exact(p.v_slope).c_str(), exact(p.speed).c_str(),
                            p.diverged ? "true" : "false");
            }
            std::printf("]}");
        }
        std::printf("\n]\n");
        return 0;
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
        if (cases.parameter) std::printf("%s = %s\n", case_name.c_str(), case_value(i).c_str());
        std::printf("  %-8s %-5s %10s %12s %10s\n", c.parameter.c_str(), "leg", "t [s]", "|omega| r/s", "v_up m/s");
        for (const ContinuationPoint& p : results[i])
            std::printf("  %-8.4g %-5s %10.1f %12.3f %10.4f%s\n", p.value, p.leg ? "back" : "out", p.time, p.mean_abs_omega,
                        p.v_slope, p.diverged ? "  diverged" : "");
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
    cmd->add_flag("--force", args->force, "overwrite an existing --record-h5 file");
    cmd->add_option("--vary", args->vary, "one continuation per value of another parameter")->type_name("NAME=V1,V2,...");
    cmd->add_option("--threads", args->threads, "threads (default: all cores)");
    cmd->add_flag("--json", args->json, "JSON: one object per case with its points");
    cmd->add_option("-o,--output", args->output, "also write a table (TSV)")->type_name("FILE.tsv");
    return [args]() -> int { return run_continuation(*args); };
}

}  // namespace snake
