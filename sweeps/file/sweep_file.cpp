#include "sweeps/file/sweep_file.hpp"

#include "classify/labels/label.hpp"
#include "engine/parameters.hpp"
#include "output/atomic_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/file/run_to_h5.hpp"
#include "sweeps/file/writer_lock.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

namespace snake {

std::string shard_text(int shard_index, int shard_count) {
    return std::to_string(shard_index) + "/" + std::to_string(shard_count);
}

double statistics_start(const out::Attrs& run) {
    const double transient = out::number_attr(run, "transient", 0);
    const double from = out::number_attr(run, "stats.stat_from", transient);
    return std::isfinite(from) && from >= 0 ? from : transient;
}

std::string verify_run_record(const out::H5File& f, std::int64_t id, out::Attrs* attrs) {
    const std::string g = run_group_name(id);
    std::size_t samples = static_cast<std::size_t>(-1);
    out::Attrs a;
    try {
        if (!f.has_run(g)) return "no group runs/" + g;
        // every attribute, each checked against the schema (a damaged one makes the run one to
        // simulate again, not a file that readers refuse later), read once for every check
        a = f.attrs(run_path(id));
        if (attrs) *attrs = a;
        if (f.has_run_dataset(g, "t")) samples = f.read_array(run_path(id) + "/t", nullptr, nullptr, run_array_expect(a, "t")).size();
    } catch (const out::H5Error& e) {
        return e.what();
    }
    return f.verify_run(g, [&](const std::string& name) { return run_array_expect(a, name, name == "t" ? static_cast<std::size_t>(-1) : samples); },
                        &a);
}

SummaryBounds summary_bounds(const out::Attrs& root) {
    SummaryBounds b;
    if (const std::int64_t n = integer_attr(root, "run_count"); n > 0) b.run_count = n;
    int index = 0, count = 1;
    char tail = 0;
    const std::string shard = out::string_attr(root, "shard");
    if (std::sscanf(shard.c_str(), "%d/%d%c", &index, &count, &tail) == 2 && count >= 1 && index >= 0 && index < count) {
        b.shard_index = index;
        b.shard_count = count;
    }
    return b;
}

std::size_t SummaryBounds::shard_runs() const {
    if (run_count <= 0) return static_cast<std::size_t>(-1);
    const auto n = static_cast<std::size_t>(run_count), i = static_cast<std::size_t>(shard_index),
               k = static_cast<std::size_t>(shard_count);
    return i >= n ? 0 : (n - i - 1) / k + 1;
}

std::string summary_id_problem(const std::vector<out::Row>& rows, const SummaryBounds& b) {
    std::map<std::int64_t, std::size_t> seen;  // id -> row
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::int64_t id = std::get<std::int64_t>(rows[r][0]);
        if (b.run_count > 0 && (id < 0 || id >= b.run_count))
            return "row " + std::to_string(r) + " lists run " + std::to_string(id) + ", outside the sweep's runs 0.." +
                   std::to_string(b.run_count - 1);
        if (id < 0) return "row " + std::to_string(r) + " lists run " + std::to_string(id) + " (a run id is not negative)";
        if (b.shard_count > 1 && id % b.shard_count != b.shard_index)
            return "row " + std::to_string(r) + " lists run " + std::to_string(id) + ", not of the file's shard " +
                   shard_text(b.shard_index, b.shard_count);
        const auto [it, fresh] = seen.emplace(id, r);
        if (!fresh)
            return "run " + std::to_string(id) + " is listed twice (rows " + std::to_string(it->second) + " and " +
                   std::to_string(r) + ")";
    }
    return {};
}

std::vector<out::Row> read_sweep_summary(const out::H5File& f, bool check_ids) {
    const SummaryBounds b = summary_bounds(f.root_attrs());
    const std::size_t declared = f.summary_rows(), most = b.shard_runs();
    if (declared > most)
        throw out::H5Error((f.path() + ": /summary") + ": declares " + std::to_string(declared) + " rows, more than the " +
                           std::to_string(most) + " runs of the sweep" +
                           (b.shard_count > 1 ? "'s shard " + shard_text(b.shard_index, b.shard_count) : std::string()) +
                           " (damaged or not written by snakesweep)");
    std::vector<out::Row> rows = f.read_summary();
    if (check_ids)
        if (const std::string why = summary_id_problem(rows, b); !why.empty())
            throw out::H5Error((f.path() + ": /summary") + ": " + why + " (damaged or not written by snakesweep)");
    return rows;
}

std::vector<std::size_t> shard_runs(std::size_t run_count, int shard_index, int shard_count) {
    std::vector<std::size_t> ids;
    for (std::size_t id = static_cast<std::size_t>(shard_index); id < run_count; id += static_cast<std::size_t>(shard_count))
        ids.push_back(id);
    return ids;
}

out::H5File open_sweep_file(const std::string& path, bool writable) {
    return out::H5File::open(path, writable, sweep_schema());
}

out::Attrs sweep_root_attributes(const SweepConfig& c, int shard_index, int shard_count) {
    out::Attrs root = root_attributes(c.text);
    root["config_path"] = c.path;
    root["config_hash"] = c.hash_hex();
    root["config_name"] = c.name;
    root["preset"] = c.preset;
    root["run_count"] = static_cast<std::int64_t>(c.run_count());
    root["shard"] = shard_text(shard_index, shard_count);
    root["complete"] = std::int64_t{0};
    std::string swept;
    for (const auto& n : c.swept()) swept += (swept.empty() ? "" : ",") + n;
    root["swept"] = swept;
    return root;
}

SweepGrid sweep_grid_of(const SweepConfig& c) {
    SweepGrid g;
    for (const Axis& a : c.axes)
        for (std::size_t p = 0; p < a.names.size() && p < a.values.size(); ++p) g.axes.emplace_back(a.names[p], a.values[p]);
    return g;
}

bool empty_sweep_file(const std::string& path) {
    try {
        out::recover_journal(path);
    } catch (const out::IoError& e) {
        throw SweepError(e.what());
    }
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_size == 0;
}

out::H5File open_to_resume(const std::string& path, const SweepConfig& c, int shard_index, int shard_count) {
    if (!out::file_exists(path)) throw SweepError(path + ": no such file to resume");
    out::H5File f = [&] {
        try {
            return open_sweep_file(path, true);
        } catch (const out::H5Error& e) {
            throw SweepError(path + ": not a sweep file to resume (" + e.what() + ")");
        }
    }();
    const out::Attrs root = f.root_attrs();
    if (const std::int64_t v = integer_attr(root, "format_version", 0); v != out::kFormatVersion)
        throw SweepError(path + " is a file of format " + std::to_string(v) + "; this program adds runs only to files of format " +
                         std::to_string(out::kFormatVersion) + " (it reads both: run the config again into a new file, "
                         "or finish this one with the version that began it, " + out::string_attr(root, "program_version") + ")");
    const std::string hash = out::string_attr(root, "config_hash");
    if (hash != c.hash_hex())
        throw SweepError(path + " was made by another config (config hash " + (hash.empty() ? "none" : hash) +
                         ", this config " + c.hash_hex() + "); refusing to resume");
    const std::string shard = out::string_attr(root, "shard"), mine = shard_text(shard_index, shard_count);
    if (shard != mine) throw SweepError(path + " holds shard " + shard + ", not " + mine);
    return f;
}

std::vector<std::string> swept_parameters(const out::Attrs& root) {
    const std::string swept = out::string_attr(root, "swept");
    std::vector<std::string> names;
    for (std::size_t at = 0; !swept.empty() && at != std::string::npos;) {
        const std::size_t comma = swept.find(',', at);
        names.push_back(swept.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
        at = comma == std::string::npos ? comma : comma + 1;
    }
    return names;
}

SweepInfo read_sweep_info(const std::string& path) { return read_sweep_info(open_sweep_file(path, false)); }

namespace {

/// Where the finished runs ended: counts of stop_reason, their simulated time against their durations.
SweepInfo::Stops stops_of(const std::vector<out::Column>& cols, const std::vector<out::Row>& rows) {
    SweepInfo::Stops s;
    const std::size_t reason = column_index(cols, "stop_reason"), stopped = column_index(cols, "stopped_at"),
                      duration = column_index(cols, "duration");
    if (reason == cols.size() || stopped == cols.size() || duration == cols.size()) return s;
    s.recorded = true;
    std::map<std::string, std::size_t> counts;
    for (const out::Row& r : rows) {
        const std::string* why = std::get_if<std::string>(&r[reason]);
        const double* at_s = std::get_if<double>(&r[stopped]);
        const double* d = std::get_if<double>(&r[duration]);
        if (!why || !at_s || !d) continue;
        ++counts[*why];
        if (why->rfind("settled", 0) == 0) ++s.settled;
        if (std::isfinite(*at_s) && std::isfinite(*d)) {
            s.simulated += *at_s;
            s.full += *d;
        }
    }
    s.reasons.assign(counts.begin(), counts.end());
    return s;
}

}  // namespace

SweepInfo read_sweep_info(const out::H5File& f) {
    const out::Attrs root = f.root_attrs();
    SweepInfo i;
    i.program = out::string_attr(root, "program");
    i.program_version = out::string_attr(root, "program_version");
    i.created = out::string_attr(root, "created");
    i.config_name = out::string_attr(root, "config_name");
    i.preset = out::string_attr(root, "preset");
    i.config_path = out::string_attr(root, "config_path");
    i.config_hash = out::string_attr(root, "config_hash");
    i.shard = out::string_attr(root, "shard");
    i.swept = out::string_attr(root, "swept");
    i.merged_from = out::string_attr(root, "merged_from");
    i.format_version = integer_attr(root, "format_version");
    i.run_count = integer_attr(root, "run_count");
    i.complete = integer_attr(root, "complete") == 1;
    i.adaptive_levels = integer_attr(root, "adaptive_levels");
    const std::vector<out::Column> cols = f.summary_columns();
    const std::vector<out::Row> rows = read_sweep_summary(f);
    i.finished = rows.size();
    std::map<std::string, std::size_t> statuses, labels;
    for (std::size_t c = 0; c < cols.size(); ++c) {
        std::map<std::string, std::size_t>* counts =
            cols[c].name == "status" ? &statuses : cols[c].name == "label" ? &labels : nullptr;
        if (!counts) continue;
        if (counts == &labels) i.labelled = true;
        for (const out::Row& r : rows)
            if (const std::string* v = std::get_if<std::string>(&r[c])) ++(*counts)[*v];
    }
    i.statuses.assign(statuses.begin(), statuses.end());
    i.labels.assign(labels.begin(), labels.end());
    // in physical order (stationary, oscillating, ..., diverged, error), as the report and the
    // ensembles show them; a word that is no label after them, by name
    const auto rank = [](const std::string& w) {
        cls::RobotLabel l{};
        return cls::robot_label_from_string(w, l) ? static_cast<int>(l) : 100;
    };
    std::stable_sort(i.labels.begin(), i.labels.end(), [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
    i.config = out::string_attr(root, "config");
    i.stops = stops_of(cols, rows);
    i.file_bytes = std::filesystem::file_size(f.path());
    if (i.run_count > 0) {
        i.shard_runs = i.run_count;
        int index = 0, count = 1;
        if (std::sscanf(i.shard.c_str(), "%d/%d", &index, &count) == 2 && count > 1 && index >= 0 && index < count)
            i.shard_runs = static_cast<std::int64_t>(shard_runs(static_cast<std::size_t>(i.run_count), index, count).size());
    }
    // Ranges: the swept parameters (comma-separated), else every numeric parameter column that varies.
    std::vector<std::string> names = swept_parameters(root);
    i.ensembles = find_ensembles(cols, rows, names);
    if (names.empty())
        names = parameter_names();
    for (const std::string& name : names) {
        const auto col = std::find_if(cols.begin(), cols.end(), [&](const out::Column& c) { return c.name == name; });
        if (col == cols.end() || col->type == out::Column::Type::str) continue;
        std::set<double> values;
        for (const out::Row& r : rows) {
            const out::AttrValue& v = r[static_cast<std::size_t>(col - cols.begin())];
            if (const double* d = std::get_if<double>(&v)) values.insert(*d);
            if (const std::int64_t* n = std::get_if<std::int64_t>(&v)) values.insert(static_cast<double>(*n));
        }
        if (values.empty() || (i.swept.empty() && values.size() < 2)) continue;
        i.ranges.push_back({name, col->units, *values.begin(), *values.rbegin(), values.size()});
    }
    return i;
}

namespace {
constexpr std::size_t kMergeCommitRuns = 64;
}  // namespace

MergeResult merge_sweep_files(const std::vector<std::string>& inputs, const std::string& output, bool force) {
    if (inputs.empty()) throw SweepError("merge: no input files");
    const WriterLock lock(output);
    if (out::file_exists(output) && !force) throw SweepError(output + " exists (use --force to overwrite)");
    std::vector<out::H5File> files;
    for (const std::string& p : inputs) files.push_back(open_sweep_file(p, false));
    const out::Attrs first = files.front().root_attrs();
    const std::string hash = out::string_attr(first, "config_hash");
    for (std::size_t i = 1; i < files.size(); ++i) {
        const std::string h = out::string_attr(files[i].root_attrs(), "config_hash");
        if (h != hash)
            throw SweepError(inputs[0] + " and " + inputs[i] + " were made by different configs (config hash " + hash +
                             " vs " + h + ")");
    }
    const std::int64_t format = integer_attr(first, "format_version", 1);
    for (std::size_t i = 1; i < files.size(); ++i)
        if (const std::int64_t v = integer_attr(files[i].root_attrs(), "format_version", 1); v != format)
            throw SweepError(inputs[0] + " and " + inputs[i] + " are files of different formats (" + std::to_string(format) +
                             " and " + std::to_string(v) + ")");
    std::map<std::int64_t, std::size_t> owner;  // run id -> input index
    std::vector<out::Row> rows;
    for (std::size_t i = 0; i < files.size(); ++i)
        for (out::Row& r : read_sweep_summary(files[i])) {
            const std::int64_t id = std::get<std::int64_t>(r[0]);
            if (owner.count(id))
                throw SweepError("run " + std::to_string(id) + " is in both " + inputs[owner[id]] + " and " + inputs[i]);
            owner[id] = i;
            rows.push_back(std::move(r));
        }
    std::sort(rows.begin(), rows.end(), [](const out::Row& x, const out::Row& y) {
        return std::get<std::int64_t>(x[0]) < std::get<std::int64_t>(y[0]);
    });
    MergeResult m;
    m.total = integer_attr(first, "run_count", static_cast<std::int64_t>(rows.size()));
    // Counted from the runs there are, not by walking every id up to the total.
    std::int64_t present = 0;
    for (const auto& [id, i] : owner) present += id >= 0 && id < m.total;
    m.missing_count = m.total - present;
    for (std::int64_t id = 0; id < m.total && static_cast<std::int64_t>(m.missing.size()) < std::min<std::int64_t>(20, m.missing_count); ++id)
        if (!owner.count(id)) m.missing.push_back(id);

    // Every run is checked as --resume checks it before it is copied: its group of this run
    // and config, its datasets of the run's shapes, reading back to its data hash; a run that
    // does not is refused (its sweep's --resume simulates it again), nothing written.
    for (const auto& [id, i] : owner) {
        out::Attrs a;
        std::string why = verify_run_record(files[i], id, &a);
        if (why.empty()) {
            const std::int64_t gid = integer_attr(a, "run_id", -1);
            if (gid != id) why = "its group holds run " + (gid >= 0 ? std::to_string(gid) : std::string("?"));
            const std::string h = out::string_attr(a, "config_hash");
            if (!h.empty() && h != hash) why = "its group was made by config " + h;
        }
        if (!why.empty())
            throw SweepError(inputs[i] + ": run " + run_group_name(id) + " cannot be trusted (" + why +
                             "); run its config with --resume -o " + inputs[i] + " to simulate it again");
    }

    out::Attrs root = first;  // its format_version with it: the runs are copied as they are
    root["shard"] = shard_text(0, 1);
    root["complete"] = static_cast<std::int64_t>(m.missing_count == 0 ? 1 : 0);
    std::string from;
    for (const auto& p : inputs) from += (from.empty() ? "" : ",") + p;
    root["merged_from"] = from;
    out::OutputFile path(output, inputs);
    {
        out::H5File dst = out::H5File::create(path.temp(), root, files.front().summary_columns());
        // A commit bounds the memory of the pending one (the file's changed pages are held until
        // it); one per run was 10,000 fsyncs for 10,000 runs, most of merge's time. The output is
        // a temporary until it is whole, so the commits are only for memory: one per
        // kMergeCommitRuns runs (a few MB of a sweep's runs).
        if (files.front().has_object("grid")) dst.copy_group_from(files.front(), "grid");
        std::size_t copied = 0;
        for (const auto& [id, i] : owner) {
            dst.copy_run_from(files[i], run_group_name(id));
            if (++copied % kMergeCommitRuns == 0) dst.flush();
        }
        dst.append_summary(rows);
        dst.flush();
    }
    path.commit();
    m.runs = rows.size();
    return m;
}

}  // namespace snake
