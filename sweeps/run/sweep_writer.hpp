// The one writer of a sweep file: opens (or resumes) it, knows which runs are still to do,
// writes each finished run whole (group, summary row), commits them in groups, and completes
// the file.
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
    /// Writes one run (its group and summary row), not yet committed; adds its wall time to
    /// result().writer_seconds.
    void write(const FinishedRun& run);
    /// Commits the runs written since the last commit (one atomic, durable flush; deferred
    /// while a reader holds the file). Group commit: a driver commits whenever no finished
    /// run is waiting to be written, and at the latest once commit_due().
    void commit();
    /// Runs written and not yet committed.
    std::size_t uncommitted() const { return uncommitted_; }
    /// kCommitRuns written since the last commit, or the first of them kCommitSeconds ago.
    bool commit_due() const;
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

    /// A kill loses at most this many runs, or this many seconds of them (--resume redoes
    /// them): the bounds of a group commit (docs/output.md; measured in
    /// docs/validation/benchmarks.md).
    static constexpr std::size_t kCommitRuns = 64;
    static constexpr double kCommitSeconds = 1.0;

private:
    WriterLock lock_;  ///< taken before the file is opened, held until the writer is gone
    out::H5File file_;
    std::vector<std::size_t> pending_;
    SweepResult result_;
    bool final_pass_ = true;
    std::size_t uncommitted_ = 0;
    std::chrono::steady_clock::time_point first_uncommitted_{};
};

}  // namespace snake
