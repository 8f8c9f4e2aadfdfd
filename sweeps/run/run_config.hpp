// A sweep config run as `snakesweep run` runs it: the driver chosen by the config and the
// process (adaptive, MPI ranks or OpenMP threads), then the file labelled; and its plan
// (`--dry-run`): the runs and the cost estimate.
//
// Errors: as run_config's comment says (SweepError, out::H5Error, write errors).
#pragma once

#include "sweeps/config/config.hpp"
#include "sweeps/run/adaptive.hpp"
#include "sweeps/run/driver.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace snake {

struct ConfigRun {
    SweepResult sweep;        ///< the sweep's figures (adaptive: over every level)
    bool adaptive = false;    ///< run by the adaptive driver ([adaptive] levels > 0)
    AdaptiveResult levels;    ///< its levels, if adaptive
    bool ranks = false;       ///< run on several MPI ranks
    bool worker = false;      ///< this process is an MPI rank other than 0: rank 0 reports
    bool labelled = false;    ///< the file's runs were labelled (classify)
};

/// Runs `config` into options.output: with `[adaptive]` levels the adaptive driver (one
/// process, threads), started by mpirun with more than one rank the MPI driver, else the
/// OpenMP driver; then, unless `label` is false or the sweep was interrupted, labels every run
/// (label_sweep_file with the config's multivariate choice). Throws SweepError (status 2: an
/// [adaptive] config on several ranks, a file of another config; see run_sweep), out::H5Error
/// (a damaged file to resume) and out::H5WriteError / out::IoError (a write failed).
ConfigRun run_config(const SweepConfig& config, const SweepOptions& options, bool label = true);

/// What `--dry-run` shows: the runs of this shard and what they will cost.
struct SweepPlan {
    std::size_t runs = 0;           ///< of this shard (ids shard_index, shard_index + shard_count, ...)
    std::vector<std::size_t> first; ///< the first ten of them
    std::size_t visited = 0;        ///< runs the figures come from (= runs: exact; else an even sample, sweep_size.hpp)
    double simulated = 0;           ///< s, simulated time of every run
    double model_simulated = 0;     ///< s, at most, of the model chaos tests ([classify] model_tests)
    double core_seconds = 0;        ///< s, estimated (estimated_core_seconds, the model tests included)
    int threads = 1;
};

SweepPlan plan_sweep(const SweepConfig& config, const SweepOptions& options, int threads);

/// The plan as text: config, runs, axes, the estimate, then the first ten runs' values.
std::string to_text(const SweepPlan& plan, const SweepConfig& config, const SweepOptions& options);

}  // namespace snake
