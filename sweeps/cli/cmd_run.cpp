// snakesweep run CONFIG.toml -o OUT.h5: the sweep.
#include "sweeps/adaptive.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/config.hpp"
#include "sweeps/config_toml.hpp"
#include "sweeps/driver.hpp"
#include "sweeps/mpi_driver.hpp"
#include "sweeps/interrupt.hpp"
#include "sweeps/label_sweep.hpp"

#include <omp.h>

#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct RunArgs {
    std::string config, output, shard;
    int threads = 0;
    bool resume = false, force = false, dry_run = false, yes = false, quiet = false, no_classify = false;
};

constexpr std::size_t kManyRuns = 1000000;

void parse_shard(const std::string& s, SweepOptions& o) {
    int i = 0, n = 0;
    char tail = 0;
    if (std::sscanf(s.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n)
        throw CLI::ValidationError("--shard", "expected I/N with 0 <= I < N, got '" + s + "'");
    o.shard_index = i;
    o.shard_count = n;
}

void dry_run(const SweepConfig& c, const SweepOptions& o, int threads) {
    const auto ids = shard_runs(c.run_count(), o.shard_index, o.shard_count);
    std::printf("config        %s (hash %s)%s%s\n", c.path.c_str(), c.hash_hex().c_str(), c.name.empty() ? "" : ": ",
                c.name.c_str());
    std::printf("runs          %zu", c.run_count());
    if (o.shard_count > 1) std::printf(" (shard %d/%d: %zu)", o.shard_index, o.shard_count, ids.size());
    std::printf("\n");
    std::string axes;
    for (const Axis& a : c.axes) {
        std::string n;
        for (const auto& name : a.names) n += (n.empty() ? "" : "+") + name;
        axes += (axes.empty() ? "" : " x ") + n + "(" + std::to_string(a.size()) + ")";
    }
    std::printf("axes          %s\n", axes.empty() ? "(none: one run)" : axes.c_str());
    double core_s = 0, sim_s = 0, model_s = 0;
    for (std::size_t id : ids) {
        const SimSpec s = c.run_spec(id);
        const double run_core = estimated_core_seconds(s);
        core_s += run_core;
        sim_s += s.numerics.duration;
        if (c.model_tests) {
            const double m = model_tests_simulated(s, c.model_options);
            model_s += m;
            core_s += run_core * m / s.numerics.duration;  // the same train, m seconds more
        }
    }
    std::printf("simulated     %.0f s in all\n", sim_s);
    if (c.model_tests) std::printf("model tests   at most %.0f s more ([classify] model_tests)\n", model_s);
    std::printf("estimate      %.0f core-seconds, about %.1f min on %d thread%s\n", core_s, core_s / threads / 60,
                threads, threads == 1 ? "" : "s");
    const auto names = c.swept();
    std::printf("\n%8s", "run_id");
    for (const auto& n : names) std::printf(" %14s", n.c_str());
    std::printf("\n");
    for (std::size_t i = 0; i < ids.size() && i < 10; ++i) {
        std::printf("%8zu", ids[i]);
        for (double v : c.swept_values(ids[i])) std::printf(" %14.6g", v);
        std::printf("\n");
    }
    if (ids.size() > 10) std::printf("     ... (%zu more)\n", ids.size() - 10);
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
    cmd->add_flag("--resume", args->resume, "complete a file made by the same config");
    cmd->add_option("--shard", args->shard, "run only shard I of N (runs with id % N == I)")->type_name("I/N");
    cmd->add_flag("--dry-run", args->dry_run, "print the runs and the cost estimate, write nothing");
    cmd->add_flag("--force", args->force, "overwrite an existing output file");
    cmd->add_flag("--yes", args->yes, "allow more than a million runs");
    cmd->add_flag("-q,--quiet", args->quiet, "no progress");
    cmd->add_flag("--no-classify", args->no_classify, "do not label the runs (snakesweep classify OUT.h5 does it later)");
    return [args]() -> int {
        SweepOptions o;
        o.output = args->output;
        o.threads = args->threads;
        o.resume = args->resume;
        o.force = args->force;
        o.progress = !args->quiet;
        try {
            if (!args->shard.empty()) parse_shard(args->shard, o);
        } catch (const CLI::ValidationError& e) {
            std::fprintf(stderr, "snakesweep run: error: %s\n", e.what());
            return kExitBadInput;
        }
        if (args->resume && args->force) {
            std::fprintf(stderr, "snakesweep run: error: --resume and --force exclude each other\n");
            return kExitBadInput;
        }
        SweepConfig config;
        try {
            config = load_config(args->config);
        } catch (const ConfigError& e) {
            std::fprintf(stderr, "snakesweep run: error: %s\n", e.what());
            return kExitBadInput;
        }
        if (config.has_continuation) {
            std::fprintf(stderr, "snakesweep run: error: %s has a [continuation]: run it with snakesweep continuation %s -o T.tsv\n",
                         args->config.c_str(), args->config.c_str());
            return kExitBadInput;
        }
        for (const auto& w : config.warnings) std::fprintf(stderr, "snakesweep run: warning: %s\n", w.c_str());
        if (config.run_count() > kManyRuns && !args->yes) {
            std::fprintf(stderr, "snakesweep run: error: %s: %zu runs (more than a million); pass --yes to run them\n",
                         args->config.c_str(), config.run_count());
            return kExitBadInput;
        }
        const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
        MpiSession* mpi = current_mpi();
        if (args->dry_run) {
            if (!mpi || mpi->rank() == 0) dry_run(config, o, threads);
            return 0;
        }
        if (const std::string why = out::output_problem(o.output, {args->config}); !o.output.empty() && !why.empty()) {
            std::fprintf(stderr, "snakesweep run: error: %s\n", why.c_str());
            return kExitBadInput;
        }
        if (o.output.empty()) {
            std::fprintf(stderr, "snakesweep run: error: -o OUT.h5 is required (or --dry-run)\n");
            return kExitBadInput;
        }
        try {
            const bool ranks = mpi && mpi->size() > 1;
            if (ranks && config.adaptive_levels > 0) {
                if (mpi->rank() == 0)
                    std::fprintf(stderr, "snakesweep run: error: an [adaptive] sweep runs in one process (with threads)\n");
                return kExitBadInput;
            }
            AdaptiveResult adaptive;
            if (config.adaptive_levels > 0) adaptive = run_adaptive(config, o);
            const SweepResult r = config.adaptive_levels > 0 ? adaptive.total
                                  : ranks                    ? run_sweep_mpi(config, o, *mpi)
                                                             : run_sweep(config, o);
            if (config.adaptive_levels > 0 && !args->quiet && !r.interrupted) {
                std::string levels;
                for (std::size_t n : adaptive.runs_per_level) levels += (levels.empty() ? "" : ", ") + std::to_string(n);
                const std::size_t ran = adaptive.runs_per_level.empty() ? 0 : adaptive.runs_per_level.back();
                std::fprintf(stderr, "snakesweep run: adaptive: %zu of the grid's %zu runs (%.0f %%); runs after each level: %s\n",
                             ran, adaptive.full, 100.0 * ran / adaptive.full, levels.c_str());
            }
            if (ranks && mpi->rank() != 0) return 0;
            for (const std::string& note : r.repaired) std::fprintf(stderr, "snakesweep run: warning: %s\n", note.c_str());
            if (r.interrupted) {
                std::fprintf(stderr, "snakesweep run: interrupted: %zu runs kept in %s; --resume continues\n",
                             r.done + r.skipped, o.output.c_str());
                if (ranks) {  // the workers wait for work: end the job
                    std::fflush(stderr);
                    mpi->abort(interrupted_exit_status(r.interrupted));
                }
                return interrupted_exit_status(r.interrupted);
            }
            if (!args->no_classify) label_sweep_file(o.output, cls::RobotThresholds{}, config.multivariate_labels);
            if (!args->quiet)
                std::fprintf(stderr,
                             "snakesweep run: %zu runs done, %zu already there, %zu failed, %.1f s -> %s (writing %.3f s, "
                             "simulations waiting on the writer %.3f s)\n",
                             r.done, r.skipped, r.failed, r.wall_seconds, o.output.c_str(), r.writer_seconds,
                             r.writer_wait_seconds);
            if (r.out_of_memory > 0) {  // recorded as status error; the command did not do its job
                std::fprintf(stderr,
                             "snakesweep run: error: %zu run(s) ran out of memory (recorded with status error in %s)\n",
                             r.out_of_memory, o.output.c_str());
                return 1;
            }
        } catch (const SweepError& e) {
            std::fprintf(stderr, "snakesweep run: error: %s\n", e.what());
            return e.status();
        } catch (const out::H5WriteError& e) {
            std::fprintf(stderr, "snakesweep run: error: %s; --resume completes %s once the cause is fixed\n", e.what(),
                         o.output.c_str());
            return 1;
        } catch (const out::H5Error& e) {  // a damaged or foreign file: bad input
            std::fprintf(stderr, "snakesweep run: error: %s\n", e.what());
            return kExitBadInput;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "snakesweep run: error: %s; --resume completes %s once the cause is fixed\n", e.what(),
                         o.output.c_str());
            return 1;
        }
        return 0;
    };
}

}  // namespace snake
