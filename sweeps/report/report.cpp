// snakesweep report: the page's files, the summary data and the output directory
// (sweeps/report/report.hpp). One run's data: report_run.cpp.
#include "sweeps/report/report.hpp"

#include "classify/labels/label.hpp"
#include "base/json.hpp"
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cmath>
#include <filesystem>

namespace snake {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = ".snakesweep-report";

std::string summary_json(const std::string& h5_path, const out::H5File& f, const SummaryTable& table,
                         const std::vector<std::string>& ids) {
    const SweepInfo info = read_sweep_info(f);
    JsonObject root;
    for (const auto& [key, value] : f.root_attrs()) root.add(key, Json::raw(out::attr_json(value)));
    JsonArray columns;
    for (const out::Column& c : table.columns())
        columns.add(JsonObject().add("name", c.name).add("units", c.units).add("type", c.type == out::Column::Type::str ? "str" : "num"));
    JsonArray rows;
    for (const out::Row& r : table.rows()) {
        JsonArray row;
        for (const out::AttrValue& v : r) row.add(Json::raw(out::attr_json(v)));
        rows.add(Json::raw("\n" + row.str()));
    }
    JsonObject run_files;
    for (const std::string& id : ids) run_files.add(id, true);
    return JsonObject()
        .add("file", fs::path(h5_path).filename().string())
        .add("root", root)
        .add("swept", swept_parameters(f.root_attrs()))  // the swept parameters in the config's order
        .add("finished", info.finished)
        .add("run_count", info.run_count)
        .add("complete", info.complete)
        .add("labelled", info.labelled)
        .add("statuses", Json::raw(json_counts(info.statuses)))
        .add("labels", Json::raw(json_counts(info.labels)))
        .add("label_table", Json::raw(cls::robot_label_table_json()))  // the colours and meanings (classify/labels/label.hpp)
        .add("ensembles", Json::raw(ensembles_json(info.ensembles)))
        .add("columns", columns)
        .add("rows", rows)
        .add("run_files", run_files)
        .str();
}

}  // namespace

ReportResult write_report(const std::string& h5_path, const std::string& out_dir, const ReportOptions& options) {
    // The output is checked (not the input nor a directory holding it or the working
    // directory; new, empty or an earlier report) before anything is read or written.
    out::OutputDir dir(out_dir, {h5_path}, kMarker);
    const out::H5File f = open_sweep_file(h5_path, false);
    const SummaryTable table = SummaryTable::read(f);
    std::vector<std::string> ids;
    for (std::size_t r = 0; r < table.size(); ++r)
        if (f.has_run(run_group_name(table.run_id(r)))) ids.push_back(run_group_name(table.run_id(r)));

    ReportResult result;
    result.directory = dir.path();
    for (std::size_t a = 0; a < report_detail::kAssetCount; ++a)
        result.bytes += dir.write(report_detail::kAssets[a].name, report_detail::kAssets[a].text);
    result.bytes += dir.write(kMarker, "a snakesweep report of " + h5_path + "\n");
    result.bytes += dir.write("data/summary.js", "snakesweepSummary(" + summary_json(h5_path, f, table, ids) + ");\n");
    for (const std::string& id : ids) {
        result.bytes +=
            dir.write("data/run_" + id + ".js", "snakesweepRun(" + report_detail::run_json(f, id, options) + ");\n");
        ++result.runs;
    }
    dir.commit();
    return result;
}

}  // namespace snake
