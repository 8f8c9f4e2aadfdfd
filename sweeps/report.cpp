// snakesweep report: the page's files, the summary data and the output directory
// (sweeps/report.hpp). One run's data: report_run.cpp.
#include "sweeps/report.hpp"

#include "engine/base/format.hpp"
#include "output/h5_file.hpp"
#include "sweeps/sweep_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace snake {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = ".snakesweep-report";

/// The run id of a summary row as the group name ("000007").
std::string group_name(std::int64_t id) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%06lld", static_cast<long long>(id));
    return buf;
}

std::string summary_json(const std::string& h5_path, const out::H5File& f, const std::vector<out::Column>& cols,
                         const std::vector<out::Row>& rows, const std::vector<std::string>& ids) {
    const SweepInfo info = read_sweep_info(h5_path);
    std::string s = "{\"file\":" + json_string(fs::path(h5_path).filename().string());
    s += ",\"root\":{";
    bool first = true;
    for (const auto& [key, value] : f.root_attrs()) {
        s += (first ? "" : ",") + json_string(key) + ":" + out::attr_json(value);
        first = false;
    }
    s += "},\"finished\":" + std::to_string(info.finished) + ",\"run_count\":" + std::to_string(info.run_count);
    s += ",\"complete\":" + std::string(info.complete ? "true" : "false");
    s += ",\"labelled\":" + std::string(info.labelled ? "true" : "false");
    s += ",\"statuses\":" + json_counts(info.statuses) + ",\"labels\":" + json_counts(info.labels);
    s += ",\"columns\":[";
    for (std::size_t c = 0; c < cols.size(); ++c) {
        const char* type = cols[c].type == out::Column::Type::str ? "str" : "num";
        s += std::string(c ? "," : "") + "{\"name\":" + json_string(cols[c].name) + ",\"units\":" +
             json_string(cols[c].units) + ",\"type\":\"" + type + "\"}";
    }
    s += "],\"rows\":[";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        s += std::string(r ? ",\n" : "\n") + "[";
        for (std::size_t c = 0; c < rows[r].size(); ++c) s += (c ? "," : "") + out::attr_json(rows[r][c]);
        s += "]";
    }
    s += "],\"run_files\":{";
    for (std::size_t i = 0; i < ids.size(); ++i) s += std::string(i ? "," : "") + json_string(ids[i]) + ":true";
    return s + "}}";
}

/// Writes `text` to dir/name; returns its size.
std::size_t write_file(const fs::path& dir, const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream os(p, std::ios::binary);
    os << text;
    os.close();
    if (!os) throw fs::filesystem_error("cannot write", p, std::make_error_code(std::errc::io_error));
    return text.size();
}

/// Refuses an output that exists and is neither an empty directory nor an earlier report.
void check_output(const fs::path& dir) {
    if (!fs::exists(dir)) return;
    if (!fs::is_directory(dir)) throw ReportError(dir.string() + " exists and is not a directory");
    if (fs::is_empty(dir) || fs::exists(dir / kMarker)) return;
    throw ReportError(dir.string() + " exists and is not a snakesweep report (no " + kMarker +
                      "); give a new or empty directory");
}

}  // namespace

ReportResult write_report(const std::string& h5_path, const std::string& out_dir, const ReportOptions& options) {
    const fs::path dir = fs::path(out_dir).lexically_normal();
    const fs::path final_dir = dir.filename().empty() ? dir.parent_path() : dir;  // "report/" -> "report"
    check_output(final_dir);
    const out::H5File f = open_sweep_file(h5_path, false);
    const std::vector<out::Column> cols = f.summary_columns();
    const std::vector<out::Row> rows = f.read_summary();
    std::size_t id_col = cols.size();
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (cols[c].name == "run_id") id_col = c;
    if (id_col == cols.size()) throw out::H5Error(h5_path + ": /summary has no run_id column");
    std::vector<std::string> ids;
    for (const out::Row& r : rows)
        if (const std::int64_t* id = std::get_if<std::int64_t>(&r[id_col]))
            if (f.has_run(group_name(*id))) ids.push_back(group_name(*id));

    const fs::path partial = final_dir.string() + ".partial";
    fs::remove_all(partial);
    ReportResult result;
    result.directory = final_dir.string();
    try {
        fs::create_directories(partial / "data");
        for (std::size_t a = 0; a < report_detail::kAssetCount; ++a)
            result.bytes += write_file(partial, report_detail::kAssets[a].name, report_detail::kAssets[a].text);
        result.bytes += write_file(partial, kMarker, "a snakesweep report of " + h5_path + "\n");
        result.bytes += write_file(partial / "data", "summary.js",
                                   "snakesweepSummary(" + summary_json(h5_path, f, cols, rows, ids) + ");\n");
        for (const std::string& id : ids) {
            result.bytes += write_file(partial / "data", "run_" + id + ".js",
                                       "snakesweepRun(" + report_detail::run_json(f, id, options) + ");\n");
            ++result.runs;
        }
        check_output(final_dir);  // still ours to replace
        fs::remove_all(final_dir);
        fs::rename(partial, final_dir);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(partial, ignored);
        throw;
    }
    return result;
}

}  // namespace snake
