#include "sweeps/run/driver.hpp"

#include "sweeps/run/interrupt.hpp"

#include "sweeps/run/progress.hpp"
#include "sweeps/run/sweep_writer.hpp"

#include "base/thread_count.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace snake {

namespace {

using Finished = FinishedRun;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Bounded hand-over from the simulating threads to the writer. It sums the time the
/// simulating threads spend waiting for room (the writer stalling them).
class Queue {
public:
    explicit Queue(std::size_t capacity) : capacity_(capacity) {}
    void push(Finished f) {
        std::unique_lock<std::mutex> lock(m_);
        if (q_.size() >= capacity_) {
            const auto t0 = std::chrono::steady_clock::now();
            not_full_.wait(lock, [&] { return q_.size() < capacity_; });
            waited_ += seconds_since(t0);
        }
        q_.push_back(std::move(f));
        not_empty_.notify_one();
    }
    /// s, summed over the pushing threads.
    double waited() {
        std::lock_guard<std::mutex> lock(m_);
        return waited_;
    }
    /// The next run if one is waiting (false at once otherwise).
    bool try_pop(Finished& f) {
        std::lock_guard<std::mutex> lock(m_);
        if (q_.empty()) return false;
        f = std::move(q_.front());
        q_.pop_front();
        not_full_.notify_one();
        return true;
    }
    bool pop(Finished& f) {
        std::unique_lock<std::mutex> lock(m_);
        not_empty_.wait(lock, [&] { return !q_.empty() || closed_; });
        if (q_.empty()) return false;
        f = std::move(q_.front());
        q_.pop_front();
        not_full_.notify_one();
        return true;
    }
    void close() {
        std::lock_guard<std::mutex> lock(m_);
        closed_ = true;
        not_empty_.notify_all();
    }

private:
    std::size_t capacity_;
    std::deque<Finished> q_;
    bool closed_ = false;
    double waited_ = 0;
    std::mutex m_;
    std::condition_variable not_empty_, not_full_;
};

}  // namespace

SweepResult run_sweep(const SweepConfig& c, const SweepOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
        throw SweepError("bad shard " + std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count));
    SweepWriter writer(c, o);
    const std::vector<std::size_t>& pending = writer.pending();
    SweepResult& res = writer.result();
    if (res.unchanged) return writer.conclude("", t0);  // a complete file resumed: nothing to run or write

    const int threads = thread_count(o.threads);
    Queue queue(static_cast<std::size_t>(2 * threads));
    Progress progress(res.planned, res.skipped, o.progress, o.on_run);
    std::string writer_error;
    std::atomic<bool> writer_failed{false};
    double writer_cpu = 0;  // s, the writer thread's (read after the join)
    std::thread writer_thread([&] {
        // Group commit: the runs written are committed whenever no finished run waits (so a
        // slow sweep commits every run at once), and at the latest every kCommitRuns runs or
        // kCommitSeconds (so a fast one does not fsync per run).
        const auto guarded = [&](auto&& step) {
            try {
                if (writer_error.empty()) step();
            } catch (const std::exception& e) {
                writer_error = e.what();
                writer_failed = true;
            }
        };
        Finished f;
        for (;;) {
            if (writer.uncommitted() > 0 && writer_error.empty()) {
                if (!queue.try_pop(f)) {
                    guarded([&] { writer.commit(); });
                    continue;
                }
            } else if (!queue.pop(f)) {
                break;
            }
            guarded([&] {
                writer.write(f);
                if (writer.commit_due()) writer.commit();
            });
            progress.tick(f.failed);
        }
        writer_cpu = SweepWriter::thread_cpu_seconds();
    });

    // A write error (a full disk) or a signal stops the sweep at once: no new run starts;
    // the runs in flight finish and are written (if the file still can be).
    InterruptGuard interrupts;
    const auto n = static_cast<long long>(pending.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long i = 0; i < n; ++i) {
        if (writer_failed || interrupt_signal() != 0) continue;
        queue.push(simulate_run(c, pending[static_cast<std::size_t>(i)]));
    }
    queue.close();
    writer_thread.join();
    progress.finish();
    res.writer_cpu_seconds = writer_cpu;
    res.writer_wait_seconds = queue.waited();
    return writer.conclude(writer_error, t0);
}

}  // namespace snake
