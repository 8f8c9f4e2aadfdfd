// One finished run of a sweep, ready for the writer: the run's datasets and attributes,
// its summary row. Also its wire format, for sending it between MPI ranks.
//
// Errors: the message decoder throws std::runtime_error for a malformed message (an MPI
// transfer gone wrong); making a finished run throws what the simulation throws.
#pragma once

#include "output/run_data.hpp"
#include "sweeps/config/config.hpp"

#include <cstdint>
#include <vector>

namespace snake {

/// The message of a run whose simulation ran out of memory (status error).
constexpr const char* kOutOfMemoryMessage = "out of memory";

struct FinishedRun {
    std::int64_t id = -1;
    out::RunData data;
    out::Row row;
    bool failed = false;   ///< diverged, or the simulation threw
};

/// Simulates run `id` of the config; never throws for a failing simulation (the run is
/// then recorded as diverged with the error as its message).
FinishedRun simulate_run(const SweepConfig& config, std::size_t id);

/// The model options of a residual run's tests ([classify] model_tests = "residual"): the
/// config's, the exponent over kResidualModelSpan (at most the run's statistics window) from
/// the run's end.
ModelChaosOptions residual_options(const SweepConfig& config, const SimSpec& spec);

std::vector<char> serialize(const FinishedRun& run);
/// Throws std::runtime_error on a malformed buffer.
FinishedRun deserialize(const std::vector<char>& bytes);

}  // namespace snake
