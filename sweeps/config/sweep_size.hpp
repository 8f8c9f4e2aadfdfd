// What a sweep asks before anything runs: how many runs (from the axes' sizes, never by
// expanding the grid), how many of them one process takes on, and what they cost (simulated
// seconds, core-seconds: exact for a small shard, from an even sample of its runs otherwise).
//
// The limit (RunLimit) is checked by the config reader (config_toml.hpp) before a run is
// expanded or validated: a grid of 1e12 runs is refused in milliseconds, not after it filled
// the memory. Without a knowing raise one process (one sweep file, one shard) takes at most
// kDefaultMaxRuns runs; raised (run --max-runs N or --yes, Python max_runs=N), at most
// kMaxFileRuns, what one file's /summary and the plan's memory serve; a larger grid is run in
// shards (--shard I/N) of at most that many runs each.
//
// Errors: none (std::bad_alloc aside).
#pragma once

#include "engine/robot_spec.hpp"
#include "sweeps/config/config.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace snake {

constexpr std::size_t kDefaultMaxRuns = 1000000;
constexpr std::size_t kMaxFileRuns = 10000000;

/// The runs one process may take on, and how the refusal tells the user to raise it.
struct RunLimit {
    std::size_t max_runs = kDefaultMaxRuns;  ///< runs of this shard (of the grid without shards)
    int shard_index = 0;                     ///< 0 <= shard_index < shard_count
    int shard_count = 1;
    /// how to raise the limit, in the words of the caller (the CLI's options, Python's keywords)
    std::string raise_hint = "run --max-runs N (at most " + std::to_string(kMaxFileRuns) +
                             " per file) or --yes; a larger grid in shards, --shard I/N";
};

/// Runs of shard `index` of `count` of a grid of `run_count` runs: the ids index,
/// index + count, ... below run_count (0 when index >= run_count).
std::size_t shard_run_count(std::size_t run_count, int index, int count);

/// Rough cost model of one run in core-seconds (calibrated by bench_engine,
/// docs/validation/benchmarks.md).
double estimated_core_seconds(const SimSpec& spec);

/// A shard's runs this many or fewer are visited one by one for a cost; more, an even sample
/// of kCostSample of them.
constexpr std::size_t kExactCostRuns = 100000;
constexpr std::size_t kCostSample = 10000;

/// Calls visit(id, weight) for every run of the shard, or for an even, deterministic sample
/// of them (the first and the last among them), `weight` being how many runs each one stands
/// for (the weights sum to the shard's run count). Returns the number of runs visited.
std::size_t visit_cost_sample(const SweepConfig& config, int shard_index, int shard_count,
                              const std::function<void(std::size_t id, double weight)>& visit);

/// The shard's simulated seconds and core-seconds (estimated_core_seconds), by visit_cost_sample.
struct SweepCost {
    std::size_t runs = 0;      ///< of the shard
    std::size_t visited = 0;   ///< runs the figures come from (= runs: exact)
    double simulated = 0;      ///< s
    double core_seconds = 0;   ///< s
};
SweepCost sweep_cost(const SweepConfig& config, int shard_index, int shard_count);

/// "about 3.2 core-hours" (seconds, minutes, hours, days or years, whichever reads best).
std::string core_time_text(double core_seconds);

}  // namespace snake
