#include "sweeps/run/sweep_writer.hpp"

#include "sweeps/run/interrupt.hpp"
#include "sweeps/file/run_to_h5.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/file/sweep_schema.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <iterator>
#include <set>

namespace snake {

namespace {

out::H5File open_output(const SweepConfig& c, const SweepOptions& o) {
    if (o.resume && !empty_sweep_file(o.output)) return open_to_resume(o.output, c, o.shard_index, o.shard_count);
    if (out::file_exists(o.output) && !o.force && !o.resume)
        throw SweepError(o.output + " exists (use --force to overwrite or --resume to complete it)");
    out::H5File f = out::H5File::create(o.output, sweep_root_attributes(c, o.shard_index, o.shard_count), summary_columns());
    write_sweep_grid(f, sweep_grid_of(c));  // committed with the first run
    return f;
}

}  // namespace

SweepWriter::SweepWriter(const SweepConfig& c, const SweepOptions& o)
    : lock_(o.output), file_(open_output(c, o)), final_pass_(o.final_pass) {
    // The summary lists finished runs; a group without a row is the trace of a writer
    // killed mid-run, and is removed.
    // Everything is checked before anything changes: a file refused half-way (a foreign group
    // under /runs, a link) is left as it was.
    std::set<std::int64_t> done;
    std::vector<out::Row> rows = read_sweep_summary(file_, false);  // its row count checked; ids below
    // A labelled file (snakesweep classify) has label columns after the run's own: drop
    // them while runs are added; classify labels the completed file again.
    const std::vector<out::Column> own = summary_columns(), have = file_.summary_columns();
    const bool labelled = have.size() != own.size();
    result_.labelled = labelled;
    if (labelled) {
        bool prefix = have.size() > own.size();
        for (std::size_t i = 0; prefix && i < own.size(); ++i) prefix = have[i].name == own[i].name;
        if (!prefix) throw SweepError(o.output + ": its /summary has other columns than this program writes");
        for (out::Row& r : rows) r.resize(own.size());
    }
    const std::vector<std::string> groups = file_.run_ids();  // every one a run group of this file
    // Every run is checked before it is trusted: its group exists, says it is this run of
    // this config, and its datasets read back to its data hash. A run that fails is removed
    // and simulated again.
    const std::string config_hash = c.hash_hex();
    std::vector<out::Row> trusted;
    const std::int64_t runs = static_cast<std::int64_t>(c.run_count());
    for (out::Row& r : rows) {
        const std::int64_t id = std::get<std::int64_t>(r[0]);
        if (id < 0 || id >= runs || id % o.shard_count != o.shard_index || done.count(id)) {
            // a row no finished run of this shard leaves: listed twice, or not one of its runs
            result_.repaired.push_back("/summary row of run " + std::to_string(id) +
                                       (done.count(id) ? ": the run is listed twice; the extra row removed"
                                                       : ": not a run of this sweep's shard; the row removed"));
            continue;
        }
        const std::string g = run_group_name(id);
        out::Attrs a;
        std::string why = verify_run_record(file_, id, &a);
        if (why.empty()) {
            const auto it = a.find("run_id");
            const std::int64_t* gid = it != a.end() ? std::get_if<std::int64_t>(&it->second) : nullptr;
            if (it != a.end() && (!gid || *gid != id))
                why = "its group holds run " + (gid ? std::to_string(*gid) : std::string("?"));
            const std::string h = out::string_attr(a, "config_hash");
            if (!h.empty() && h != config_hash) why = "its group was made by config " + h;
        }
        if (!why.empty()) {  // its group (if any) goes with the untrusted ones below
            result_.repaired.push_back("run " + g + ": " + why + "; simulating it again");
            continue;
        }
        done.insert(id);
        trusted.push_back(std::move(r));
    }
    std::vector<std::size_t> mine = shard_runs(c.run_count(), o.shard_index, o.shard_count);
    if (!o.only.empty()) {
        std::vector<std::size_t> only = o.only, subset;
        std::sort(only.begin(), only.end());
        std::set_intersection(mine.begin(), mine.end(), only.begin(), only.end(), std::back_inserter(subset));
        mine = std::move(subset);
    }
    result_.planned = mine.size();
    for (std::size_t id : mine)
        if (done.count(static_cast<std::int64_t>(id))) ++result_.skipped;
        else pending_.push_back(id);
    // A resumed file with every run trusted, nothing to remove and nothing to do, already
    // complete where this pass would complete it: left as it is, labels and all (rewriting it
    // would only grow it, and relabelling would redo the model tests).
    std::vector<std::string> stray;  // groups of no trusted run
    for (const std::string& g : groups)
        if (!done.count(std::stoll(g))) stray.push_back(g);
    result_.unchanged = o.resume && pending_.empty() && trusted.size() == rows.size() && stray.empty() &&
                        (!final_pass_ || integer_attr(file_.root_attrs(), "complete") == 1);
    if (result_.unchanged) return;
    // Then the changes: the summary of the trusted runs, and every other group removed.
    if (labelled) file_.rewrite_summary(own, trusted);
    else if (trusted.size() != rows.size()) file_.replace_summary(trusted);
    for (const std::string& g : stray) file_.delete_run(g);
    file_.flush();
}

void SweepWriter::write(const FinishedRun& run) {
    const auto t0 = std::chrono::steady_clock::now();
    file_.write_run(run.data);
    file_.append_summary({run.row});
    if (uncommitted_++ == 0) first_uncommitted_ = t0;
    ++result_.done;
    if (run.failed) ++result_.failed;
    if (run.failed && out::string_attr(run.data.attrs, "message") == kOutOfMemoryMessage) ++result_.out_of_memory;
    result_.writer_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void SweepWriter::commit() {
    if (uncommitted_ == 0) return;
    const auto t0 = std::chrono::steady_clock::now();
    // One atomic commit for the group; deferred (not waited for) while a reader has the file open.
    file_.flush(false);
    uncommitted_ = 0;
    ++result_.commits;
    result_.writer_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool SweepWriter::commit_due() const {
    return uncommitted_ >= kCommitRuns ||
           (uncommitted_ > 0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - first_uncommitted_).count() >= kCommitSeconds);
}

double SweepWriter::thread_cpu_seconds() {
    rusage use{};
    if (getrusage(RUSAGE_THREAD, &use) != 0) return 0;
    return static_cast<double>(use.ru_utime.tv_sec + use.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(use.ru_utime.tv_usec + use.ru_stime.tv_usec);
}

void SweepWriter::finish() {
    // The rows are read back from the file rather than kept: the writer's memory does not
    // grow with the runs (a summary row is a few kB), only this last step's does.
    std::vector<out::Row> rows = file_.read_summary();
    std::sort(rows.begin(), rows.end(), [](const out::Row& a, const out::Row& b) {
        return std::get<std::int64_t>(a[0]) < std::get<std::int64_t>(b[0]);
    });
    file_.replace_summary(rows);
    if (final_pass_) file_.set_attr("/", "complete", std::int64_t{1});
    file_.flush();
}

SweepResult SweepWriter::conclude(const std::string& error, std::chrono::steady_clock::time_point started) {
    if (!error.empty()) throw SweepError(error + "; --resume completes it once the cause is fixed", 1);
    if (interrupt_signal() != 0) {
        commit();  // every run written is kept
        result_.interrupted = interrupt_signal();  // not complete: --resume continues
    } else if (!result_.unchanged) {
        finish();  // the summary in run order: the file does not depend on who finished first
    }
    result_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result_;
}

}  // namespace snake
