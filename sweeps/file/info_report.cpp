#include "sweeps/file/info_report.hpp"

#include "base/json.hpp"

#include "base/format.hpp"

#include <algorithm>

namespace snake {

namespace {

std::string counts_text(const std::vector<std::pair<std::string, std::size_t>>& counts) {
    std::string s;
    for (const auto& [name, n] : counts) s += (s.empty() ? "" : ", ") + name + " " + std::to_string(n);
    return s.empty() ? "none" : s;
}

std::string size_text(std::uintmax_t bytes) {
    char buf[32];
    if (bytes < 10000) std::snprintf(buf, sizeof buf, "%ju bytes", bytes);
    else if (bytes < 10000000) std::snprintf(buf, sizeof buf, "%.1f kB", static_cast<double>(bytes) / 1e3);
    else std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(bytes) / 1e6);
    return buf;
}

std::string range_text(const SweepInfo::Range& r) {
    std::string s = r.name + " " + exact(r.min);
    if (r.values > 1) s += ".." + exact(r.max);
    if (!r.units.empty() && r.units != "1") s += " " + r.units;
    return s + " (" + std::to_string(r.values) + (r.values == 1 ? " value)" : " values)");
}

/// What --resume would still do, or "" for a complete file.
std::string resume_text(const SweepInfo& i) {
    if (i.complete || i.shard_runs <= 0) return "";
    if (i.adaptive_levels > 0)
        return "--resume continues the adaptive refinement (" + std::to_string(i.finished) + " of at most " +
               std::to_string(i.run_count) + " grid runs done)";
    const std::int64_t left = i.shard_runs - static_cast<std::int64_t>(i.finished);
    return "--resume would run the " + std::to_string(left > 0 ? left : 0) + " runs left of " +
           std::to_string(i.shard_runs) + (i.shard_runs == i.run_count ? "" : " in this shard");
}

JsonArray ranges_json(const SweepInfo& i) {
    JsonArray a;
    for (const SweepInfo::Range& r : i.ranges)
        a.add(JsonObject().add("name", r.name).add("units", r.units).add("min", r.min).add("max", r.max).add("values", r.values));
    return a;
}

/// The ensembles, a line per cell (at most kCellLines), or "" for a file that is none.
constexpr std::size_t kCellLines = 20;
std::string ensembles_text(const Ensembles& e) {
    if (!e.any()) return "";
    std::size_t fewest = e.cells.front().members.size(), most = fewest;
    for (const EnsembleCell& c : e.cells) {
        fewest = std::min(fewest, c.members.size());
        most = std::max(most, c.members.size());
    }
    std::string axes;
    for (const std::string& a : e.axes) axes += (axes.empty() ? "" : ", ") + a;
    std::string t = strprintf("ensembles %zu %s%s, %s seeds each%s\n", e.cells.size(), e.cells.size() == 1 ? "cell" : "cells",
                              axes.empty() ? "" : (" of " + axes).c_str(),
                              fewest == most ? std::to_string(most).c_str() : (std::to_string(fewest) + " to " + std::to_string(most)).c_str(),
                              e.labelled ? "" : " (not labelled: statuses)");
    for (std::size_t k = 0; k < e.cells.size() && k < kCellLines; ++k) {
        const EnsembleCell& c = e.cells[k];
        std::string shares;
        for (std::size_t l = 0; l < e.labels.size(); ++l) {
            const EnsembleCell::Share& s = c.labels[l];
            if (s.count == 0) continue;
            shares += strprintf("%s%s %zu (%.0f %%, 95 %% %.0f-%.0f %%)", shares.empty() ? "" : ", ", e.labels[l].c_str(),
                                s.count, 100 * s.interval.share, 100 * s.interval.low, 100 * s.interval.high);
        }
        t += strprintf("          %s (%zu runs): %s\n", cell_text(e, c).c_str(), c.members.size(), shares.c_str());
    }
    if (e.cells.size() > kCellLines)
        t += strprintf("          (%zu more cells: info --json or export --ensembles)\n", e.cells.size() - kCellLines);
    return t;
}

}  // namespace

/// The runs' ends: how many settled early and the simulated time against the durations.
std::string stops_text(const SweepInfo::Stops& s) {
    if (!s.recorded || s.full <= 0) return "";
    return strprintf("stops     %s; simulated %.0f s of %.0f s (%.0f %%)\n", counts_text(s.reasons).c_str(), s.simulated, s.full,
                     100 * s.simulated / s.full);
}

Json stops_json(const SweepInfo::Stops& s) {
    if (!s.recorded) return Json::null();
    return JsonObject()
        .add("reasons", Json::raw(json_counts(s.reasons)))
        .add("settled", s.settled)
        .add("simulated_seconds", s.simulated)
        .add("duration_seconds", s.full);
}

std::string to_json(const SweepInfo& i, const std::string& path, bool with_config) {
    JsonObject o;
    o.add("file", path).add("program", i.program).add("program_version", i.program_version)
        .add("format_version", i.format_version).add("created", i.created).add("config_name", i.config_name)
        .add("config_path", i.config_path).add("config_hash", i.config_hash).add("preset", json_if(!i.preset.empty(), i.preset))
        .add("shard", i.shard).add("swept", i.swept).add("run_count", i.run_count).add("finished", i.finished)
        .add("complete", i.complete).add("adaptive_levels", i.adaptive_levels).add("labelled", i.labelled)
        .add("statuses", Json::raw(json_counts(i.statuses))).add("labels", Json::raw(json_counts(i.labels)))
        .add("file_bytes", static_cast<unsigned long long>(i.file_bytes)).add("shard_runs", i.shard_runs)
        .add("resume", resume_text(i)).add("ranges", ranges_json(i)).add("ensembles", Json::raw(ensembles_json(i.ensembles)))
        .add("stops", stops_json(i.stops));
    if (with_config) o.add("config", i.config);
    return o.str() + "\n";
}

std::string to_text(const SweepInfo& i, const std::string& path, bool with_config) {
    std::string t;
    const std::string of = i.run_count > 0 ? std::to_string(i.run_count) : std::string("?");
    // Text from the file (names, the config) is printed terminal-safe: a crafted name
    // cannot send escape sequences to the terminal.
    const auto T = [](const std::string& text) { return terminal_text(text); };
    t += strprintf("file      %s\n", T(path).c_str());
    t += strprintf("program   %s %s, format %lld, created %s\n", T(i.program).c_str(), T(i.program_version).c_str(),
                static_cast<long long>(i.format_version), T(i.created).c_str());
    if (!i.config_hash.empty())
        t += strprintf("config    %s%s%s, hash %s\n", T(i.config_name).c_str(), i.config_name.empty() ? "" : " ",
                    T(i.config_name.empty() ? i.config_path : "(" + i.config_path + ")").c_str(),
                    T(i.config_hash).c_str());
    if (!i.preset.empty()) t += strprintf("preset    %s\n", T(i.preset).c_str());
    if (!i.swept.empty()) t += strprintf("swept     %s\n", T(i.swept).c_str());
    for (std::size_t r = 0; r < i.ranges.size(); ++r)
        t += strprintf("%s%s\n", r == 0 ? "ranges    " : "          ", T(range_text(i.ranges[r])).c_str());
    if (!i.shard.empty()) t += strprintf("shard     %s\n", T(i.shard).c_str());
    if (!i.merged_from.empty()) t += strprintf("merged    from %s\n", T(i.merged_from).c_str());
    t += strprintf("runs      %zu finished of %s%s%s\n", i.finished, of.c_str(),
                i.adaptive_levels > 0 ? " (an adaptive sweep: it runs a part of the grid)" : "",
                i.complete ? ", complete" : ", not complete (--resume continues)");
    t += strprintf("status    %s\n", T(counts_text(i.statuses)).c_str());
    t += strprintf("labels    %s\n", i.labelled ? T(counts_text(i.labels)).c_str() : "not labelled (snakesweep classify)");
    t += terminal_text(ensembles_text(i.ensembles), true);
    t += terminal_text(stops_text(i.stops), true);
    const std::string resume = resume_text(i);
    if (!resume.empty()) t += strprintf("resume    %s\n", resume.c_str());
    t += strprintf("size      %s\n", size_text(i.file_bytes).c_str());
    if (with_config) t += strprintf("\n# config the file was made from\n%s%s", terminal_text(i.config, true).c_str(),
                             i.config.empty() || i.config.back() == '\n' ? "" : "\n");
    return t;
}

}  // namespace snake
