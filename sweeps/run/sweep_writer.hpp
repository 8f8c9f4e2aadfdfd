// The one writer of a sweep file: opens (or resumes) it, knows which runs are still to do,
// writes each finished run whole (group, summary row, flush), and completes the file.
//
// Errors: SweepError (an output that exists, a summary of other columns; a write error with
// status 1), out::H5WriteError for a failed write.
#pragma once

#include "output/h5_file.hpp"
#include "sweeps/run/driver.hpp"
#include "sweeps/run/finished_run.hpp"
#include "sweeps/file/writer_lock.hpp"

#include <chrono>
#include <string>

namespace snake {

class SweepWriter {
public:
    /// Throws SweepError (file exists, another config, another shard, no file to resume).
    SweepWriter(const SweepConfig& config, const SweepOptions& options);

    /// Run ids of this shard not yet in the file, in run order.
    const std::vector<std::size_t>& pending() const { return pending_; }
    /// Writes and commits one run; adds its wall time to result().writer_seconds.
    void write(const FinishedRun& run);
    /// Sorts /summary by run id and marks the file complete.
    void finish();
    /// How a driver ends a sweep: a write error (`error`, not empty) throws SweepError with
    /// status 1; a signal leaves the file resumable and records it; else finish(). Returns
    /// the result with its wall time since `started`.
    SweepResult conclude(const std::string& error, std::chrono::steady_clock::time_point started);
    SweepResult& result() { return result_; }

    /// The calling thread's CPU time (user + system), s: the writer thread's (rank 0's) share
    /// of a sweep, SweepResult::writer_cpu_seconds.
    static double thread_cpu_seconds();

private:
    WriterLock lock_;  ///< taken before the file is opened, held until the writer is gone
    out::H5File file_;
    std::vector<std::size_t> pending_;
    SweepResult result_;
    bool final_pass_ = true;
};

}  // namespace snake
