// The sweep driver: runs the simulations of a SweepConfig on OpenMP threads and writes
// them, from one writer thread, into one HDF5 file.
//
// - Runs are scheduled dynamically (they differ in cost). Each finished run goes through
//   a bounded queue to the writer, so memory stays bounded however many runs there are.
// - The runs written are committed in groups (SweepWriter::commit): whenever no finished run
//   waits, at the latest every kCommitRuns runs or kCommitSeconds. A killed sweep leaves a
//   file holding every run committed (all but at most the last group), and `resume`
//   completes it (checked by the config hash).
// - When the sweep completes, /summary is sorted by run id, so the file's content does not
//   depend on the number of threads or the order the runs finished in.
//
// Errors: run_sweep throws SweepError (status 2: an output that exists without --force or
// --resume, a file of another config, a bad shard; status 1: a write error, after which
// --resume completes the file), out::H5Error for a damaged file to resume. A run that
// fails is recorded with its status, never thrown.
#pragma once

#include "sweeps/config/config.hpp"
#include "sweeps/run/progress.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace snake {

struct SweepOptions {
    std::string output;
    int threads = 0;            ///< 0: all cores (OpenMP's default)
    bool resume = false;
    bool force = false;
    int shard_index = 0;        ///< run only ids with id % shard_count == shard_index
    int shard_count = 1;
    bool progress = true;       ///< progress on stderr
    /// Not empty: run only these ids (of this shard), e.g. one level of an adaptive sweep.
    std::vector<std::size_t> only;
    /// false: the file is not marked complete at the end (more levels follow).
    bool final_pass = true;
    /// Called after every finished run (on the writer's thread): progress for a caller such
    /// as the Python module, besides the line on stderr.
    ProgressCallback on_run;
};

struct SweepResult {
    std::size_t planned = 0;    ///< runs of this shard
    std::size_t skipped = 0;    ///< already in the file (resume)
    std::size_t done = 0;       ///< run now
    std::size_t failed = 0;     ///< diverged or error
    std::size_t out_of_memory = 0;  ///< of the failed: the simulation ran out of memory (the command then exits 1)
    int interrupted = 0;        ///< the signal that stopped the sweep early (SIGINT, SIGTERM), else 0
    double wall_seconds = 0;
    // The writer's figures (the writer thread's; with MPI, rank 0's)
    double writer_seconds = 0;       ///< s, time in writing finished runs to the file and committing them
    std::size_t commits = 0;         ///< durable commits of runs (group commit: SweepWriter::commit)
    std::size_t rank0_runs = 0;      ///< with MPI: the runs rank 0 simulated itself (beside writing)
    double writer_cpu_seconds = 0;   ///< s, the writing thread's CPU time (user + system) over the sweep
    /// s, summed over the simulating threads: time blocked on a full hand-over (MPI: rank 0's
    /// time from receiving a run to handing that worker its next one; the write comes after)
    double writer_wait_seconds = 0;
    std::vector<std::string> repaired;  ///< runs of a resumed file that failed their check (then run again)
    /// a resumed file that was complete, every run trusted: nothing written
    bool unchanged = false;
    bool labelled = false;  ///< the resumed file's /summary held the label columns (with unchanged: not labelled again)
};


/// Runs the sweep. Throws SweepError on a file problem (exists without --force or
/// --resume; resume of a file of another config; unreadable file).
SweepResult run_sweep(const SweepConfig& config, const SweepOptions& options);

}  // namespace snake
