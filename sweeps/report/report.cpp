// snakesweep report: the page's files, the summary data and the output directory
// (sweeps/report/report.hpp). One run's data: report_run.cpp.
#include "sweeps/report/report.hpp"

#include "engine/base/format.hpp"
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cmath>
#include <filesystem>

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
    const SweepInfo info = read_sweep_info(f);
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
    s += ",\"ensembles\":" + ensembles_json(info.ensembles);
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

}  // namespace

ReportResult write_report(const std::string& h5_path, const std::string& out_dir, const ReportOptions& options) {
    // The output is checked (not the input nor a directory holding it or the working
    // directory; new, empty or an earlier report) before anything is read or written.
    out::OutputDir dir(out_dir, {h5_path}, kMarker);
    const out::H5File f = open_sweep_file(h5_path, false);
    const std::vector<out::Column> cols = f.summary_columns();
    const std::vector<out::Row> rows = read_sweep_summary(f);
    std::size_t id_col = cols.size();
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (cols[c].name == "run_id") id_col = c;
    if (id_col == cols.size()) throw out::H5Error(h5_path + ": /summary has no run_id column");
    std::vector<std::string> ids;
    for (const out::Row& r : rows)
        if (const std::int64_t* id = std::get_if<std::int64_t>(&r[id_col]))
            if (f.has_run(group_name(*id))) ids.push_back(group_name(*id));

    ReportResult result;
    result.directory = dir.path();
    for (std::size_t a = 0; a < report_detail::kAssetCount; ++a)
        result.bytes += dir.write(report_detail::kAssets[a].name, report_detail::kAssets[a].text);
    result.bytes += dir.write(kMarker, "a snakesweep report of " + h5_path + "\n");
    result.bytes += dir.write("data/summary.js", "snakesweepSummary(" + summary_json(h5_path, f, cols, rows, ids) + ");\n");
    for (const std::string& id : ids) {
        result.bytes +=
            dir.write("data/run_" + id + ".js", "snakesweepRun(" + report_detail::run_json(f, id, options) + ");\n");
        ++result.runs;
    }
    dir.commit();
    return result;
}

}  // namespace snake
