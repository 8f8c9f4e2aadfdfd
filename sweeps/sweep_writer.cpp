#include "sweeps/sweep_writer.hpp"

#include "sweeps/run_to_h5.hpp"

#include <algorithm>
#include <set>

namespace snake {

namespace {

using out::file_exists;

std::string shard_text(const SweepOptions& o) {
    return std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
}

out::H5File open_output(const SweepConfig& c, const SweepOptions& o) {
    if (o.resume) {
        if (!file_exists(o.output)) throw SweepError(o.output + ": no such file to resume");
        out::H5File f = out::H5File::open(o.output, true);
        const out::Attrs root = f.root_attrs();
        const std::string hash = out::string_attr(root, "config_hash");
        if (hash != c.hash_hex())
            throw SweepError(o.output + " was made by another config (config hash " + (hash.empty() ? "none" : hash) +
                             ", this config " + c.hash_hex() + "); refusing to resume");
        const std::string shard = out::string_attr(root, "shard");
        if (shard != shard_text(o)) throw SweepError(o.output + " holds shard " + shard + ", not " + shard_text(o));
        return f;
    }
    if (file_exists(o.output) && !o.force)
        throw SweepError(o.output + " exists (use --force to overwrite or --resume to complete it)");
    out::Attrs root = root_attributes(c.text);
    root["config_path"] = c.path;
    root["config_hash"] = c.hash_hex();
    root["config_name"] = c.name;
    root["run_count"] = static_cast<std::int64_t>(c.run_count());
    root["shard"] = shard_text(o);
    root["complete"] = std::int64_t{0};
    std::string swept;
    for (const auto& n : c.swept()) swept += (swept.empty() ? "" : ",") + n;
    root["swept"] = swept;
    return out::H5File::create(o.output, root, summary_columns());
}

}  // namespace

SweepWriter::SweepWriter(const SweepConfig& c, const SweepOptions& o) : file_(open_output(c, o)) {
    // The summary lists finished runs; a group without a row is the trace of a writer
    // killed mid-run, and is removed.
    std::set<std::int64_t> done;
    rows_ = file_.read_summary();
    // A labelled file (snakesweep classify) has label columns after the run's own: drop
    // them while runs are added; classify labels the completed file again.
    const std::vector<out::Column> own = summary_columns(), have = file_.summary_columns();
    if (have.size() != own.size()) {
        bool prefix = have.size() > own.size();
        for (std::size_t i = 0; prefix && i < own.size(); ++i) prefix = have[i].name == own[i].name;
        if (!prefix) throw SweepError(o.output + ": its /summary has other columns than this program writes");
        for (out::Row& r : rows_) r.resize(own.size());
        file_.rewrite_summary(own, rows_);
    }
    for (const out::Row& r : rows_) done.insert(std::get<std::int64_t>(r[0]));
    for (const std::string& g : file_.run_ids())
        if (!done.count(std::stoll(g))) file_.delete_run(g);
    file_.flush();
    const std::vector<std::size_t> mine = shard_runs(c.run_count(), o.shard_index, o.shard_count);
    result_.planned = mine.size();
    for (std::size_t id : mine)
        if (done.count(static_cast<std::int64_t>(id))) ++result_.skipped;
        else pending_.push_back(id);
}

void SweepWriter::write(const FinishedRun& run) {
    file_.write_run(run.data);
    file_.append_summary({run.row});
    // The crash-safe metadata cache only grows (~300 kB a run): release it now and then.
    if (++since_reopen_ >= 20) {
        file_.reopen();
        since_reopen_ = 0;
    } else {
        file_.flush();
    }
    rows_.push_back(run.row);
    ++result_.done;
    if (run.failed) ++result_.failed;
}

void SweepWriter::finish() {
    std::sort(rows_.begin(), rows_.end(), [](const out::Row& a, const out::Row& b) {
        return std::get<std::int64_t>(a[0]) < std::get<std::int64_t>(b[0]);
    });
    file_.replace_summary(rows_);
    file_.set_attr("/", "complete", std::int64_t{1});
    file_.flush();
}

}  // namespace snake
