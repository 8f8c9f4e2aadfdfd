// The sweep over MPI ranks (built only when OpenMPI is found).
//
// Rank 0 is the coordinator and the one writer; ranks 1..N-1 simulate. A worker sends
// a message (empty at first, then its finished run) and gets back the next run id, or -1
// when there is nothing left: ranks that finish early ask for more. Rank 0 writes every run
// through the same SweepWriter as the threaded driver, so the file equals a one-process
// sweep; it hands a worker its next run before it writes the one received, so that no worker
// waits on the file. Each worker simulates one run at a time. SIGINT / SIGTERM (which mpirun forwards to
// every rank) stop the sweep: rank 0 stops at once, abandoning the runs in flight (every run
// written is committed), reports the interruption and ends the job; the workers ignore the
// signal so that rank 0 can do so.
#include "sweeps/run/mpi_driver.hpp"

#include "sweeps/run/interrupt.hpp"
#include "sweeps/run/progress.hpp"
#include "sweeps/run/sweep_writer.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

namespace snake {

namespace {

constexpr int kTagResult = 1;
constexpr int kTagWork = 2;

void send_work(int rank, std::int64_t id) { MPI_Send(&id, 1, MPI_INT64_T, rank, kTagWork, MPI_COMM_WORLD); }

SweepResult coordinate(SweepWriter& writer, const SweepOptions& o, int size) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<std::size_t> pending = writer.pending();
    SweepResult& res = writer.result();
    Progress progress(res.planned, res.skipped, o.progress, o.on_run);
    InterruptGuard interrupts;
    std::size_t next = 0;
    int running = size - 1;
    std::string error;
    while (running > 0) {
        // Polled, not blocking, so that a signal is seen at once: mpirun kills the ranks a
        // second after it forwards SIGTERM, so the runs in flight are abandoned (every run
        // written so far is committed) and the caller ends the job (MpiSession::abort).
        MPI_Status st;
        int ready = 0;
        MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &ready, &st);
        if (interrupt_signal() != 0) break;
        if (!ready) {
            if (writer.uncommitted() > 0 && error.empty()) {  // group commit: nothing waits, commit now
                try {
                    writer.commit();
                } catch (const std::exception& e) {
                    error = e.what();
                }
                continue;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        int bytes = 0;
        MPI_Get_count(&st, MPI_CHAR, &bytes);
        std::vector<char> buf(static_cast<std::size_t>(bytes));
        const auto received = std::chrono::steady_clock::now();
        MPI_Recv(buf.data(), bytes, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        // The worker gets its next run before this one is written: it does not wait on the
        // file (a write failure stops the hand-out from the next request on; the run in
        // flight then is not written, and --resume runs it).
        if (next < pending.size() && error.empty() && interrupt_signal() == 0) {
            send_work(st.MPI_SOURCE, static_cast<std::int64_t>(pending[next++]));
        } else {
            send_work(st.MPI_SOURCE, -1);
            --running;
        }
        res.writer_wait_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - received).count();
        if (!buf.empty() && error.empty()) {
            try {
                const FinishedRun run = deserialize(buf);
                writer.write(run);
                if (writer.commit_due()) writer.commit();
                progress.tick(run.failed);
            } catch (const std::exception& e) {
                error = e.what();  // stop handing out work; let every worker finish
            }
        }
    }
    progress.finish();
    res.writer_cpu_seconds = SweepWriter::thread_cpu_seconds();  // rank 0 does nothing but coordinate and write
    return writer.conclude(error, t0);
}

void work(const SweepConfig& c) {
    InterruptGuard interrupts;  // the signal is rank 0's to act on
    std::vector<char> message;  // empty: "give me work"
    for (;;) {
        MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
        std::int64_t id = -1;
        MPI_Recv(&id, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (id < 0) return;
        message = serialize(simulate_run(c, static_cast<std::size_t>(id)));
    }
}

}  // namespace

bool mpi_available() { return true; }

MpiSession::MpiSession(int* argc, char*** argv) {
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int status) { MPI_Abort(MPI_COMM_WORLD, status); }

SweepResult run_sweep_mpi(const SweepConfig& c, const SweepOptions& o, const MpiSession& mpi) {
    if (mpi.size() < 2) return run_sweep(c, o);
    // Rank 0 opens the file (which may fail: it exists, another config, ...) and tells
    // every rank whether to go on.
    std::unique_ptr<SweepWriter> writer;
    std::string error;
    if (mpi.rank() == 0) {
        try {
            writer = std::make_unique<SweepWriter>(c, o);
        } catch (const std::exception& e) {
            error = e.what();
        }
    }
    int ok = error.empty() ? 1 : 0;
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (!ok) {
        if (mpi.rank() == 0) throw SweepError(error);
        return SweepResult{};
    }
    if (mpi.rank() == 0) return coordinate(*writer, o, mpi.size());
    work(c);
    return SweepResult{};
}

}  // namespace snake
