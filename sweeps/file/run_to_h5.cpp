#include "sweeps/file/run_to_h5.hpp"

#include "engine/parameters.hpp"
#include "base/format.hpp"
#include "output/output_file.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <sstream>

#ifndef SNAKESWEEP_VERSION
#define SNAKESWEEP_VERSION "0.0.0"
#endif

namespace snake {

namespace {

using out::Array;
using out::AttrValue;
using out::Column;

std::vector<std::string> wheel_names(int wheels) {
    std::vector<std::string> n;
    for (int w = 0; w < wheels; ++w) n.push_back("car" + std::to_string(w / 2) + (w % 2 ? "_right" : "_left"));
    return n;
}

std::vector<std::string> joint_names(int joints) {
    std::vector<std::string> n;
    for (int j = 0; j < joints; ++j) n.push_back("car" + std::to_string(j) + "_car" + std::to_string(j + 1));
    return n;
}

Array array(const char* name, const std::vector<double>& data, std::size_t rows, std::size_t cols, bool f32, const char* units,
            const char* description, std::vector<std::string> columns = {}) {
    Array a;
    a.name = name;
    a.data = data;
    a.cols = cols;
    a.rows = rows;
    a.float32 = f32;
    a.units = units;
    a.description = description;
    a.column_names = std::move(columns);
    return a;
}

struct StatField {
    const char* name;
    const char* units;
    const char* description;
    double RunStats::*member;
};
const StatField kStats[] = {
    {"mean_omega", "rad/s", "mean wheel rate over the statistics window (t >= transient), all wheels", &RunStats::mean_omega},
    {"mean_abs_omega", "rad/s", "mean |wheel rate| over the statistics window, all wheels", &RunStats::mean_abs_omega},
    {"mean_speed", "m/s", "mean planar speed of the train's centre of mass over the window", &RunStats::mean_speed},
    {"mean_v_forward", "m/s", "mean centre-of-mass velocity along the initial heading (< 0: it went backwards)",
     &RunStats::mean_v_forward},
    {"v_slope", "m/s", "mean centre-of-mass velocity up the slope", &RunStats::mean_v_slope},
    {"displacement", "m", "planar centre-of-mass displacement over the window", &RunStats::displacement},
    {"stat_window", "s", "length of the statistics window (duration - transient, shorter for a run stopped early)",
     &RunStats::window},
    {"stat_from", "s", "time of the statistics window's first sample (the transient, later for a run stopped early)",
     &RunStats::from},
};

/// A record's stop reason; "error" for a run that could not be carried out (no run made it).
std::string stop_reason_of(const RunRecord& rec) {
    return rec.status == RunStatus::error ? std::string("error") : rec.stop_reason;
}

}  // namespace

std::vector<Column> summary_columns() {
    std::vector<Column> c;
    c.push_back({"run_id", Column::Type::i64, "", "the run's number in the config's grid (its group /runs/<id>)"});
    for (const ParamInfo& p : parameter_table())
        c.push_back({p.name, Column::Type::f64, p.units, std::string(p.help) + " (the value the physics used)"});
    for (const ParamInfo* f : car_fields())
        c.push_back({car_list_key(*f), Column::Type::str, f->units, std::string(f->help) + ", per car, head first"});
    c.push_back({"status", Column::Type::str, "", "ok, diverged (a physical blow-up) or error (the run's message says why)"});
    for (const StatField& f : kStats) c.push_back({f.name, Column::Type::f64, f.units, f.description});
    c.push_back({"stopped_at", Column::Type::f64, "s", "time the run ended: its duration, or earlier (diverged, settled)"});
    c.push_back({"stop_reason", Column::Type::str, "",
                 "why it ended there: duration, diverged, error, or settled: <label> (early_stop)"});
    c.push_back({"wall_time", Column::Type::f64, "s", "wall-clock time of the run"});
    return c;
}

out::Row to_summary_row(std::int64_t id, const SimSpec& spec, const RunRecord& rec) {
    out::Row r;
    r.emplace_back(std::in_place_type<std::int64_t>, id);
    for (const ParamInfo& p : parameter_table()) r.emplace_back(std::in_place_type<double>, used_value(p, spec));
    for (const ParamInfo* f : car_fields()) r.emplace_back(std::in_place_type<std::string>, car_values_text(spec, *f));
    r.emplace_back(std::in_place_type<std::string>, to_string(rec.status));
    for (const StatField& f : kStats) r.emplace_back(std::in_place_type<double>, rec.stats.*(f.member));
    r.emplace_back(std::in_place_type<double>, rec.stopped_at);
    r.emplace_back(std::in_place_type<std::string>, stop_reason_of(rec));
    r.emplace_back(std::in_place_type<double>, rec.wall_seconds);
    return r;
}

out::RunData to_run_data(std::int64_t id, const SimSpec& spec, const RunRecord& rec, const std::vector<std::string>* keep) {
    out::RunData d;
    d.id = run_group_name(id);
    const auto W = static_cast<std::size_t>(rec.wheels), J = static_cast<std::size_t>(rec.joints);
    const std::size_t T = rec.samples();
    d.arrays.push_back(array("t", rec.t, T, 1, false, "s", "sample times"));
    d.arrays.push_back(array("omega", rec.omega, T, W, true, "rad/s", "wheel angular velocity relative to its car",
                             wheel_names(rec.wheels)));
    d.arrays.push_back(array("phi", rec.phi, T, W, false, "rad", "measured wheel angle, unwrapped", wheel_names(rec.wheels)));
    d.arrays.push_back(array("x", rec.x, T, W, true, "1", "membrane potential of the wheel's neuron", wheel_names(rec.wheels)));
    d.arrays.push_back(array("head_pose", rec.head_pose, T, 4, false, "m,m,m,rad", "first car: position and heading",
                             {"x", "y", "z", "heading"}));
    d.arrays.push_back(array("tail_pose", rec.tail_pose, T, 4, false, "m,m,m,rad", "last car: position and heading",
                             {"x", "y", "z", "heading"}));
    d.arrays.push_back(array("com", rec.com, T, 3, false, "m", "centre of mass of the train", {"x", "y", "z"}));
    d.arrays.push_back(array("joint_yaw", rec.joint_yaw, T, J, true, "rad", "yaw of car i+1 relative to car i",
                             joint_names(rec.joints)));
    d.arrays.push_back(array("joint_pitch", rec.joint_pitch, T, J, true, "rad", "pitch of car i+1 relative to car i",
                             joint_names(rec.joints)));
    d.arrays.push_back(array("v_slope", rec.v_slope, T, 1, false, "m/s", "centre-of-mass velocity up the slope"));
    auto pose_names = [](const char* what, std::size_t n) {
        std::vector<std::string> c;
        for (std::size_t i = 0; i < n; ++i)
            for (const char* q : {"_x", "_y", "_yaw"}) c.push_back(what + std::to_string(i) + q);
        return c;
    };
    const std::size_t cars = T ? rec.pose.size() / (3 * T) : 0, boxes = T ? rec.box_pose.size() / (3 * T) : 0;
    d.arrays.push_back(array("pose", rec.pose, T, 3 * cars, true, "m,m,rad",
                             "every car body: x, y, yaw (wrapped), head first", pose_names("car", cars)));
    if (boxes > 0)
        d.arrays.push_back(array("box_pose", rec.box_pose, T, 3 * boxes, true, "m,m,rad",
                                 "every movable box: x, y, yaw (wrapped)", pose_names("box", boxes)));

    if (keep)  // a sweep's `record`: the datasets it keeps
        d.arrays.erase(std::remove_if(d.arrays.begin(), d.arrays.end(),
                                      [&](const Array& a) { return std::find(keep->begin(), keep->end(), a.name) == keep->end(); }),
                       d.arrays.end());
    // the run's arena and cars (format 2: datasets, sweep_schema.hpp), whatever `record` keeps
    for (out::Array& t : run_tables(spec)) d.arrays.push_back(std::move(t));
    for (const ParamInfo& p : parameter_table()) d.attrs[p.name] = used_value(p, spec);
    for (const ParamInfo& p : parameter_table())
        if (*p.units) d.attrs[std::string("units.") + p.name] = std::string(p.units);
    d.attrs["status"] = std::string(to_string(rec.status));
    d.attrs["message"] = rec.message;
    for (const StatField& f : kStats) d.attrs[std::string("stats.") + f.name] = rec.stats.*(f.member);
    d.attrs["stopped_at"] = rec.stopped_at;
    d.attrs["stop_reason"] = stop_reason_of(rec);
    d.attrs["wall_time"] = rec.wall_seconds;
    d.attrs["record_hash"] = hex16(rec.hash());
    return d;
}

out::Attrs root_attributes(const std::string& config_text) {
    out::Attrs a;
    a["program"] = std::string("snakesweep");
    a["program_version"] = std::string(SNAKESWEEP_VERSION);
    a["config"] = config_text;
    const std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    a["created"] = std::string(buf);
    return a;
}

void write_whole_file(const std::string& path, const std::string& command_text, const std::vector<out::RunData>& runs,
                      const std::vector<out::Row>& rows, const std::vector<std::string>& inputs) {
    out::Attrs a = root_attributes(command_text);
    a["run_count"] = static_cast<std::int64_t>(runs.size());
    a["complete"] = std::int64_t{1};
    out::OutputFile file(path, inputs);
    {
        out::H5File f = out::H5File::create(file.temp(), a, summary_columns());
        for (const out::RunData& run : runs) f.write_run(run);
        f.append_summary(rows);
        f.flush();
    }
    file.commit();
}

}  // namespace snake
