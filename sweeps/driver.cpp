#include "sweeps/driver.hpp"

#include "engine/simulation.hpp"
#include "output/h5_file.hpp"
#include "sweeps/progress.hpp"
#include "sweeps/run_to_h5.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <set>
#include <sys/stat.h>
#include <thread>

namespace snake {

namespace {

bool file_exists(const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0;
}

struct Finished {
    std::int64_t id;
    out::RunData data;
    out::Row row;
    bool failed;
};

/// Bounded hand-over from the simulating threads to the writer.
class Queue {
public:
    explicit Queue(std::size_t capacity) : capacity_(capacity) {}
    void push(Finished f) {
        std::unique_lock<std::mutex> lock(m_);
        not_full_.wait(lock, [&] { return q_.size() < capacity_; });
        q_.push_back(std::move(f));
        not_empty_.notify_one();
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
    std::mutex m_;
    std::condition_variable not_empty_, not_full_;
};

std::string str_attr(const out::Attrs& a, const std::string& k) {
    auto it = a.find(k);
    if (it == a.end() || !std::holds_alternative<std::string>(it->second)) return {};
    return std::get<std::string>(it->second);
}

out::H5File open_output(const SweepConfig& c, const SweepOptions& o) {
    if (o.resume) {
        if (!file_exists(o.output)) throw SweepError(o.output + ": no such file to resume");
        out::H5File f = out::H5File::open(o.output, true);
        const out::Attrs root = f.root_attrs();
        const std::string hash = str_attr(root, "config_hash");
        if (hash != c.hash_hex())
            throw SweepError(o.output + " was made by another config (config hash " + (hash.empty() ? "none" : hash) +
                             ", this config " + c.hash_hex() + "); refusing to resume");
        const std::string shard = str_attr(root, "shard");
        const std::string mine = std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
        if (shard != mine) throw SweepError(o.output + " holds shard " + shard + ", not " + mine);
        return f;
    }
    if (file_exists(o.output) && !o.force)
        throw SweepError(o.output + " exists (use --force to overwrite or --resume to complete it)");
    out::Attrs root = root_attributes(c.text);
    root["config_path"] = c.path;
    root["config_hash"] = c.hash_hex();
    root["config_name"] = c.name;
    root["run_count"] = static_cast<std::int64_t>(c.run_count());
    root["shard"] = std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
    root["complete"] = std::int64_t{0};
    std::string swept;
    for (const auto& n : c.swept()) swept += (swept.empty() ? "" : ",") + n;
    root["swept"] = swept;
    return out::H5File::create(o.output, root, summary_columns());
}

Finished simulate_one(const SweepConfig& c, std::size_t id) {
    const SimSpec spec = c.run_spec(id);
    RunRecord rec;
    try {
        rec = simulate(spec);
    } catch (const std::exception& e) {
        rec = RunRecord{};
        rec.status = RunStatus::diverged;
        rec.message = std::string("error: ") + e.what();
    }
    const auto sid = static_cast<std::int64_t>(id);
    out::RunData data = to_run_data(sid, spec, rec);
    return Finished{sid, std::move(data), to_summary_row(sid, spec, rec), rec.status != RunStatus::ok};
}

}  // namespace

std::vector<std::size_t> shard_runs(std::size_t run_count, int shard_index, int shard_count) {
    std::vector<std::size_t> ids;
    for (std::size_t id = static_cast<std::size_t>(shard_index); id < run_count; id += static_cast<std::size_t>(shard_count))
        ids.push_back(id);
    return ids;
}

double estimated_core_seconds(const SimSpec& spec) {
    // bench_engine, 20 iterations at 1 ms (docs/benchmarks.md): about (0.5 + 8.5 cars)
    // microseconds per step, nearly all of it in Bullet's solver (so ~ iterations).
    const double per_step = (0.5 + 8.5 * spec.cars) * 1e-6 * spec.numerics.solver_iterations / 20.0;
    return spec.numerics.duration / spec.numerics.dt * per_step;
}

SweepResult run_sweep(const SweepConfig& c, const SweepOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
        throw SweepError("bad shard " + std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count));
    out::H5File file = open_output(c, o);

    // What is already there: the summary lists finished runs; a group without a row is the
    // trace of a writer killed mid-run, and is removed.
    std::set<std::int64_t> done;
    std::vector<out::Row> rows = file.read_summary();
    for (const out::Row& r : rows) done.insert(std::get<std::int64_t>(r[0]));
    for (const std::string& g : file.run_ids())
        if (!done.count(std::stoll(g))) file.delete_run(g);
    file.flush();

    SweepResult res;
    const std::vector<std::size_t> mine = shard_runs(c.run_count(), o.shard_index, o.shard_count);
    res.planned = mine.size();
    std::vector<std::size_t> pending;
    for (std::size_t id : mine)
        if (done.count(static_cast<std::int64_t>(id))) ++res.skipped;
        else pending.push_back(id);

    const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
    Queue queue(static_cast<std::size_t>(2 * threads));
    Progress progress(res.planned, res.skipped, o.progress);
    std::string writer_error;
    std::thread writer([&] {
        Finished f;
        while (queue.pop(f)) {
            try {
                if (writer_error.empty()) {
                    file.write_run(f.data);
                    file.append_summary({f.row});
                    file.flush();
                    rows.push_back(f.row);
                }
            } catch (const std::exception& e) {
                writer_error = e.what();
            }
            ++res.done;
            if (f.failed) ++res.failed;
            progress.tick(f.failed);
        }
    });

    const auto n = static_cast<long long>(pending.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long i = 0; i < n; ++i) queue.push(simulate_one(c, pending[static_cast<std::size_t>(i)]));
    queue.close();
    writer.join();
    progress.finish();
    if (!writer_error.empty()) throw SweepError("writing " + o.output + ": " + writer_error);

    // Complete: the summary in run order, so the file does not depend on who finished first.
    std::sort(rows.begin(), rows.end(), [](const out::Row& a, const out::Row& b) {
        return std::get<std::int64_t>(a[0]) < std::get<std::int64_t>(b[0]);
    });
    file.replace_summary(rows);
    file.set_attr("/", "complete", std::int64_t{1});
    file.flush();
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace snake
