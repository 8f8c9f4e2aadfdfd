// snakesweep simulate: one simulation, written to HDF5 as run 000000 with a one-row summary.
#include "base/format.hpp"
#include "base/json.hpp"
#include "engine/simulation.hpp"
#include "sweeps/run/early_stop.hpp"
#include "output/h5_file.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/command_record.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/studies/model_chaos.hpp"
#include "sweeps/file/run_to_h5.hpp"
#include "sweeps/cli/spec_options.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct SimulateArgs {
    SpecOptions spec;
    std::string output;
    bool force = false;
    bool quiet = false;
    bool json = false;
    bool model = false;
    ModelChaosOptions model_options;
    bool no_cross = false;
};

void print_json(const SimulateArgs& args, const RunRecord& rec, const ModelChaosResult& model) {
    const std::string text = JsonObject()
                                 .add("status", to_string(rec.status))
                                 .add("message", rec.message)
                                 .add("samples", rec.samples())
                                 .add("stopped_at", rec.stopped_at)
                                 .add("stop_reason", rec.stop_reason)
                                 .add("mean_omega", rec.stats.mean_omega)
                                 .add("mean_speed", rec.stats.mean_speed)
                                 .add("v_forward", rec.stats.mean_v_forward)
                                 .add("v_slope", rec.stats.mean_v_slope)
                                 .add("wall_seconds", rec.wall_seconds)
                                 .add("output", args.output)
                                 .add("model_tests", args.model ? Json::raw(to_json(model)) : Json::null())
                                 .str();
    std::printf("%s\n", text.c_str());
}

void print_text(const SimulateArgs& args, const SimSpec& spec, const RunRecord& rec, const ModelChaosResult& model) {
    std::printf("status        %s%s%s\n", to_string(rec.status), rec.message.empty() ? "" : ": ", rec.message.c_str());
    std::printf("samples       %zu (%.0f Hz over %.3f s)\n", rec.samples(), spec.numerics.record_rate, rec.stopped_at);
    std::printf("stopped       at %.3f s: %s\n", rec.stopped_at, rec.stop_reason.c_str());
    std::printf("window        t >= %.3f s\n", rec.stats.from);
    std::printf("mean_omega    %.6f rad/s\n", rec.stats.mean_omega);
    std::printf("mean_speed    %.6f m/s\n", rec.stats.mean_speed);
    std::printf("v_forward     %.6f m/s\n", rec.stats.mean_v_forward);
    std::printf("v_slope       %.6f m/s\n", rec.stats.mean_v_slope);
    std::printf("wall_time     %.3f s (%.1fx real time)\n", rec.wall_seconds, rec.stopped_at / rec.wall_seconds);
    std::printf("output        %s\n", args.output.c_str());
    if (args.model) std::printf("%s", to_text(model).c_str());
}

int run_simulate(const SimulateArgs& args, const std::string& command_line) {
    SimSpec spec;
    SpecOptions opts = args.spec;
    if (!opts.values.count("transient")) {
        const double duration = opts.values.count("duration") ? opts.values.at("duration") : spec.numerics.duration;
        opts.values["transient"] = default_transient(duration);
    }
    apply_spec_options(opts, spec);
    ModelChaosOptions mo = args.model_options;
    mo.cross_distance = !args.no_cross;
    if (args.model)
        for (const SpecError& e : mo.validate()) {
            std::string flag = "--model-" + e.field;
            std::replace(flag.begin(), flag.end(), '_', '-');
            bad_input(flag + ": " + e.message);
        }
    out::check_output(args.output, {});
    if (out::file_exists(args.output) && !args.force) bad_input(args.output + " exists (use --force to overwrite)");
    Simulation sim(spec);
    const RunRecord rec = sim.run(early_stop_control(spec));  // --early-stop: as a sweep's run
    ModelChaosResult model;
    if (args.model) model = model_chaos_tests(spec, mo);
    out::RunData run = to_run_data(0, spec, rec);
    if (args.model) add_model_chaos(model, run);
    write_whole_file(args.output, command_line, {run}, {to_summary_row(0, spec, rec)});
    if (args.json) print_json(args, rec, model);
    else if (!args.quiet) print_text(args, spec, rec, model);
    return 0;
}

}  // namespace

CommandRunner add_simulate_command(CLI::App& app) {
    auto args = std::make_shared<SimulateArgs>();
    CLI::App* cmd = app.add_subcommand("simulate", "run one simulation and write it to HDF5");
    cmd->footer(
        "The transient left out of the statistics defaults to 2/3 of the duration.\n"
        "Example: snakesweep simulate --cars 5 --k 2 --a 1 --slope 0 --duration 60 --reverse -o run.h5");
    add_spec_options(*cmd, args->spec);
    cmd->add_option("-o,--output", args->output, "HDF5 file to write")->required()->type_name("FILE");
    cmd->add_flag("--force", args->force, "overwrite an existing output file");
    cmd->add_flag("-q,--quiet", args->quiet, "print nothing on success");
    cmd->add_flag("--json", args->json, "print the result as one JSON object");
    cmd->add_flag("--model-tests", args->model,
                  "also test the model for chaos: the largest Lyapunov exponent from a twin simulation "
                  "(Benettin) and the cross-distance test of Wernecke, Sandor and Gros (docs/classify.md); "
                  "stored as model_* attributes of the run");
    // their rules: ModelChaosOptions::validate (the config's [classify] obeys the same)
    cmd->add_option("--model-interval", args->model_options.interval, "s, renormalization interval of the exponent")
        ->capture_default_str();
    cmd->add_option("--model-pairs", args->model_options.pairs, "pairs of the cross-distance test (3 to 1000)")
        ->capture_default_str();
    cmd->add_option("--model-max-horizon", args->model_options.max_horizon,
                    "s, longest horizon of the cross-distance test")
        ->capture_default_str();
    cmd->add_flag("--no-cross-distance", args->no_cross, "the exponent only");
    return [args, cmd]() { return run_simulate(*args, recorded_command_line(*cmd)); };
}

}  // namespace snake
