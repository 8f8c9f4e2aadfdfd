// snakesweep run CONFIG.toml -o OUT.h5: the sweep.
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/spec_options.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/run/interrupt.hpp"
#include "sweeps/run/mpi_driver.hpp"
#include "sweeps/run/run_config.hpp"

#include "base/thread_count.hpp"

#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct RunArgs {
    std::string config, output, shard, preset;
    int threads = 0;
    std::size_t max_runs = kDefaultMaxRuns;
    bool resume = false, force = false, dry_run = false, yes = false, quiet = false, no_classify = false;
};

void parse_shard(const std::string& s, SweepOptions& o) {
    int i = 0, n = 0;
    char tail = 0;
    if (std::sscanf(s.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n)
        bad_input("--shard: expected I/N with 0 <= I < N, got '" + s + "'");
    o.shard_index = i;
    o.shard_count = n;
}

SweepConfig load_runnable(const RunArgs& args, const SweepOptions& o) {
    RunLimit limit;
    limit.max_runs = args.yes ? kMaxFileRuns : args.max_runs;
    limit.shard_index = o.shard_index;
    limit.shard_count = o.shard_count;
    limit.raise_hint = "--max-runs N (at most " + std::to_string(kMaxFileRuns) + " per file; --yes: that many)";
    SweepConfig config = load_config(args.config, args.preset, limit);
    if (config.has_continuation)
        bad_input(args.config + " has a [continuation]: run it with snakesweep continuation " + args.config + " -o T.tsv");
    for (const auto& w : config.warnings) warning(w);
    return config;
}

void report(const ConfigRun& r, const SweepOptions& o, bool quiet) {
    if (r.adaptive && !quiet && !r.sweep.interrupted) {
        std::string levels;
        for (std::size_t n : r.levels.runs_per_level) levels += (levels.empty() ? "" : ", ") + std::to_string(n);
        const std::size_t ran = r.levels.runs_per_level.empty() ? 0 : r.levels.runs_per_level.back();
        char b[160];
        std::snprintf(b, sizeof b, "adaptive: %zu of the grid's %zu runs (%.0f %%); runs after each level: ", ran,
                      r.levels.full, 100.0 * ran / r.levels.full);
        note(b + levels);
    }
    for (const std::string& repaired : r.sweep.repaired) warning(repaired);
    if (quiet || r.sweep.interrupted) return;
    if (r.sweep.unchanged && !r.adaptive) {
        note("nothing to do: " + o.output + " is complete (" + std::to_string(r.sweep.skipped) + " runs" +
             (r.sweep.labelled ? ", labelled" : ", labelled now") + "); it was left as it was" +
             (r.sweep.labelled ? " (snakesweep classify labels it again)" : " but for the labels"));
        return;
    }
    char b[320];
    std::snprintf(b, sizeof b, "%zu runs done, %zu already there, %zu failed, %.1f s -> %s (writing %.3f s in %zu "
                  "commits, simulations waiting on the writer %.3f s)", r.sweep.done, r.sweep.skipped, r.sweep.failed,
                  r.sweep.wall_seconds, o.output.c_str(), r.sweep.writer_seconds, r.sweep.commits,
                  r.sweep.writer_wait_seconds);
    note(b);
    if (r.ranks) note(std::to_string(r.sweep.rank0_runs) + " of the " + std::to_string(r.sweep.done) +
                      " runs simulated by rank 0 beside writing, the others by ranks 1.." +
                      std::to_string(current_mpi() ? current_mpi()->size() - 1 : 1));
}

int run(const RunArgs& args) {
    SweepOptions o;
    o.output = args.output;
    o.threads = args.threads;
    o.resume = args.resume;
    o.force = args.force;
    o.progress = !args.quiet;
    if (!args.shard.empty()) parse_shard(args.shard, o);
    if (args.resume && args.force) bad_input("--resume and --force exclude each other");
    const SweepConfig config = load_runnable(args, o);
    MpiSession* mpi = current_mpi();
    if (args.dry_run) {
        if (!mpi || mpi->rank() == 0)
            std::printf("%s", to_text(plan_sweep(config, o, thread_count(o.threads)), config, o).c_str());
        return 0;
    }
    if (!o.output.empty()) out::check_output(o.output, {args.config});
    else bad_input("-o OUT.h5 is required (or --dry-run)");
    ConfigRun r;
    try {
        r = run_config(config, o, !args.no_classify);
    } catch (const out::H5WriteError& e) {
        failure(std::string(e.what()) + "; --resume completes " + o.output + " once the cause is fixed");
    } catch (const SweepError&) {
        throw;
    } catch (const out::H5Error&) {  // a damaged or foreign file: bad input
        throw;
    } catch (const std::exception& e) {
        failure(std::string(e.what()) + "; --resume completes " + o.output + " once the cause is fixed");
    }
    if (r.worker) return 0;
    report(r, o, args.quiet);
    if (r.sweep.interrupted) {
        note("interrupted: " + std::to_string(r.sweep.done + r.sweep.skipped) + " runs kept in " + o.output +
             "; --resume continues");
        if (r.ranks) {  // the workers wait for work: end the job
            std::fflush(stderr);
            mpi->abort(interrupted_exit_status(r.sweep.interrupted));
        }
        return interrupted_exit_status(r.sweep.interrupted);
    }
    if (r.sweep.out_of_memory > 0)  // recorded as status error; the command did not do its job
        failure(std::to_string(r.sweep.out_of_memory) + " run(s) ran out of memory (recorded with status error in " +
                o.output + ")");
    return 0;
}

}  // namespace

CommandRunner add_run_command(CLI::App& app) {
    auto args = std::make_shared<RunArgs>();
    CLI::App* cmd = app.add_subcommand("run", "run a sweep config and write every run to one HDF5 file");
    cmd->footer("Example: snakesweep run sweeps/examples/phase_diagram.toml -o pd.h5 --threads 2\n"
                "         snakesweep run CONFIG.toml -o pd.h5 --resume     (complete a stopped sweep)");
    cmd->add_option("config", args->config, "sweep config (TOML), see docs/config.md")->required()->type_name("CONFIG.toml");
    cmd->add_option("-o,--output", args->output, "HDF5 file to write")->type_name("OUT.h5");
    cmd->add_option("--threads", args->threads, "threads (default: all cores)")->check(CLI::Range(1, 4096));
    add_preset_check(cmd->add_option("--preset", args->preset,
                                     "named settings applied before the config's [fixed] and [vary] (as a preset key in it; "
                                     "refused if it names one too): " + preset_names() + " (docs/config.md)"));
    cmd->add_flag("--resume", args->resume, "complete a file made by the same config");
    cmd->add_option("--shard", args->shard, "run only shard I of N (runs with id % N == I)")->type_name("I/N");
    cmd->add_flag("--dry-run", args->dry_run, "print the runs and the cost estimate, write nothing");
    cmd->add_flag("--force", args->force, "overwrite an existing output file");
    cmd->add_option("--max-runs", args->max_runs,
                    "refuse a sweep of more runs (in this shard) than this; default " + std::to_string(kDefaultMaxRuns) +
                        ", at most " + std::to_string(kMaxFileRuns) + " (one file)")
        ->check(CLI::Range(std::size_t{1}, kMaxFileRuns))
        ->type_name("N");
    cmd->add_flag("--yes", args->yes, "allow up to " + std::to_string(kMaxFileRuns) + " runs (--max-runs " +
                                          std::to_string(kMaxFileRuns) + ")");
    cmd->add_flag("-q,--quiet", args->quiet, "no progress");
    cmd->add_flag("--no-classify", args->no_classify, "do not label the runs (snakesweep classify OUT.h5 does it later)");
    return [args]() { return run(*args); };
}

}  // namespace snake
