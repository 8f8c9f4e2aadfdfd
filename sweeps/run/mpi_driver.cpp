// The sweep over MPI ranks (built only when OpenMPI is found).
//
// Rank 0 is the coordinator and the one writer, and simulates too on --threads threads
// (1 if not given) beside its coordinating thread; ranks 1..N-1 simulate. A worker sends
// a message (empty at first, then its finished run) and gets back the next run id, or -1
// when there is nothing left: ranks that finish early ask for more. Rank 0 writes every run
// through the same SweepWriter as the threaded driver, so the file equals a one-process
// sweep; it hands a worker its next run before it writes the one received, so that no worker
// waits on the file. Each worker simulates one run at a time. SIGINT / SIGTERM (which mpirun forwards to
// every rank) stop the sweep: rank 0 stops at once, abandoning the runs in flight (its own
// too; every run written is committed), reports the interruption and ends the job; the
// workers ignore the signal so that rank 0 can do so.
#include "sweeps/run/mpi_driver.hpp"

#include "sweeps/run/interrupt.hpp"
#include "sweeps/run/progress.hpp"
#include "sweeps/run/sweep_writer.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

namespace snake {

namespace {

constexpr int kTagResult = 1;
constexpr int kTagWork = 2;

void send_work(int rank, std::int64_t id) { MPI_Send(&id, 1, MPI_INT64_T, rank, kTagWork, MPI_COMM_WORLD); }

// What rank 0's own simulating threads share with the coordinating thread. Held by a
// shared_ptr: after a signal the threads are let go with their run in flight (mpirun kills
// the ranks a second later), so nothing of theirs may live on the coordinator's stack.
struct OwnRuns {
    std::mutex m;          // guards next and done
    std::size_t next = 0;  // the hand-out, shared by the workers and rank 0's own threads
    std::vector<std::size_t> pending;
    std::deque<FinishedRun> done;
    std::atomic<bool> stopped{false};  // a write error or a signal: no new run starts anywhere
    std::atomic<int> running{0};       // own threads still simulating
    std::atomic<std::size_t> simulated{0};

    bool take(std::size_t& id) {
        std::lock_guard<std::mutex> lock(m);
        if (next >= pending.size() || stopped || interrupt_signal() != 0) return false;
        id = pending[next++];
        return true;
    }
    bool pop(FinishedRun& run) {
        std::lock_guard<std::mutex> lock(m);
        if (done.empty()) return false;
        run = std::move(done.front());
        done.pop_front();
        return true;
    }
    bool idle() {
        std::lock_guard<std::mutex> lock(m);
        return done.empty();
    }
};

SweepResult coordinate(SweepWriter& writer, const SweepConfig& c, const SweepOptions& o, int size) {
    const auto t0 = std::chrono::steady_clock::now();
    SweepResult& res = writer.result();
    Progress progress(res.planned, res.skipped, o.progress, o.on_run);
    InterruptGuard interrupts;
    const auto own = std::make_shared<OwnRuns>();
    own->pending = writer.pending();
    std::string error;  // the first write error
    // Rank 0 simulates too, on --threads threads (1 if not given): the coordinating thread
    // only polls, hands out and writes, so rank 0 does not leave its core to the writer.
    const int n_own = o.threads > 0 ? o.threads : 1;
    own->running = n_own;
    std::vector<std::thread> own_threads;
    for (int i = 0; i < n_own; ++i)
        own_threads.emplace_back([own, config = &c] {  // the config outlives the job (MpiSession::abort)
            std::size_t id = 0;
            while (own->take(id)) {
                FinishedRun run = simulate_run(*config, id);
                std::lock_guard<std::mutex> lock(own->m);
                own->done.push_back(std::move(run));
                ++own->simulated;
            }
            --own->running;
        });
    const auto write = [&](const FinishedRun& run) {
        if (!error.empty()) return;
        try {
            writer.write(run);
            if (writer.commit_due()) writer.commit();
            progress.tick(run.failed);
        } catch (const std::exception& e) {
            error = e.what();  // stop handing out work; let every worker finish
            own->stopped = true;
        }
    };
    const auto write_own = [&] {  // rank 0's own finished runs
        FinishedRun run;
        while (own->pop(run)) write(run);
    };
    int running = size - 1;
    for (;;) {
        write_own();
        if (running == 0 && own->running == 0 && own->idle()) break;
        // Polled, not blocking, so that a signal is seen at once: mpirun kills the ranks a
        // second after it forwards SIGTERM, so the runs in flight are abandoned (every run
        // written so far is committed) and the caller ends the job (MpiSession::abort).
        if (interrupt_signal() != 0) break;
        MPI_Status st;
        int ready = 0;
        if (running > 0) MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &ready, &st);
        if (!ready) {
            if (own->idle() && writer.uncommitted() > 0 && error.empty()) {  // group commit: nothing waits
                try {
                    writer.commit();
                } catch (const std::exception& e) {
                    error = e.what();
                    own->stopped = true;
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
        std::size_t id = 0;
        if (own->take(id)) {
            send_work(st.MPI_SOURCE, static_cast<std::int64_t>(id));
        } else {
            send_work(st.MPI_SOURCE, -1);
            --running;
        }
        res.writer_wait_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - received).count();
        if (!buf.empty() && error.empty()) {
            try {
                write(deserialize(buf));
            } catch (const std::exception& e) {
                error = e.what();
                own->stopped = true;
            }
        }
    }
    own->stopped = true;
    if (interrupt_signal() != 0) {
        // rank 0's runs in flight are abandoned like the workers': let the threads go (they
        // hold only `own` and the config) and report at once; conclude() commits what was written
        for (std::thread& t : own_threads) t.detach();
    } else {
        for (std::thread& t : own_threads) t.join();
        write_own();
    }
    res.rank0_runs = own->simulated;
    progress.finish();
    res.writer_cpu_seconds = SweepWriter::thread_cpu_seconds();  // the coordinating thread's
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
    if (mpi.rank() == 0) return coordinate(*writer, c, o, mpi.size());
    work(c);
    return SweepResult{};
}

}  // namespace snake
