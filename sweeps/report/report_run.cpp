// One run of a report: its attributes, omega(t) of two wheels with their spectra, and its
// ground trace, as one JSON object (sweeps/report/report.hpp).
#include "classify/signal/spectrum.hpp"
#include "base/json.hpp"
#include "output/h5_file.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace snake::report_detail {

namespace {

/// A row-major rows x cols table read from the file.
struct Table {
    std::vector<double> v;
    std::size_t rows = 0, cols = 0;
    double at(std::size_t r, std::size_t c) const { return v[r * cols + c]; }
};

Table read(const out::H5File& f, const std::string& id, const std::string& name, const out::ArrayExpect& expect = {}) {
    Table t;
    if (f.has_run_dataset(id, name)) t.v = f.read_array("runs/" + id + "/" + name, &t.rows, &t.cols, expect);
    return t;
}

/// A number for a picture: 6 significant digits, null for NaN and infinities.
Json num(double v) { return Json::rounded(v, 6); }

/// Every `stride`-th sample of column c (and the last one) as a JSON array.
JsonArray column_json(const Table& t, std::size_t c, std::size_t stride) {
    JsonArray a;
    for (std::size_t r = 0; r < t.rows; r += stride) a.add(num(t.at(r, c)));
    if (t.rows > 0 && (t.rows - 1) % stride != 0) a.add(num(t.at(t.rows - 1, c)));
    return a;
}

JsonArray array_json(const std::vector<double>& v) {
    JsonArray a;
    for (double x : v) a.add(num(x));
    return a;
}

/// The Welch spectrum of column c over the samples at t >= from, at most `max_points` bins
/// (every n-th), or null if fewer than 64 samples are left.
Json spectrum_json(const Table& t, const Table& omega, std::size_t c, double from, std::size_t max_points) {
    std::vector<double> x;
    for (std::size_t r = 0; r < omega.rows; ++r)
        if (t.v[r] >= from) x.push_back(omega.at(r, c));
    if (x.size() < 64 || t.rows < 2) return Json::null();
    const double dt = t.v[1] - t.v[0];
    const cls::Psd p = cls::welch(x, dt);
    const std::size_t stride = std::max<std::size_t>(1, (p.freq.size() + max_points - 1) / max_points);
    std::vector<double> f, pw;
    for (std::size_t i = 1; i < p.freq.size(); i += stride) {  // bin 0 (the mean) is left out
        f.push_back(p.freq[i]);
        pw.push_back(p.power[i]);
    }
    return JsonObject().add("f", array_json(f)).add("p", array_json(pw));
}

/// The run's tables (walls, boxes, ramps, cars: sweep_schema.hpp, of either format), each as
/// an array of objects by field name.
JsonObject tables_json(const out::H5File& f, const std::string& id, const out::Attrs& attrs) {
    JsonObject o;
    for (const out::Array& a : read_run_tables(f, std::stoll(id), attrs)) {
        JsonArray rows;
        for (std::size_t r = 0; r < a.rows; ++r) {
            JsonObject row;
            for (std::size_t c = 0; c < a.cols && c < a.column_names.size(); ++c) row.add(a.column_names[c], a.data[r * a.cols + c]);
            rows.add(row);
        }
        o.add(a.name, rows);
    }
    return o;
}

}  // namespace

std::string run_json(const out::H5File& f, const std::string& id, const ReportOptions& options) {
    const std::size_t max_points = std::max<std::size_t>(10, options.max_points);
    const out::Attrs attrs = f.attrs("runs/" + id);
    JsonObject a;
    for (const auto& [key, value] : attrs) a.add(key, Json::raw(out::attr_json(value)));
    JsonObject s;
    s.add("id", id).add("attrs", a).add("tables", tables_json(f, id, attrs));
    // every shape checked against the run's record before it is read (sweep_file.hpp)
    const Table t = read(f, id, "t", run_array_expect(attrs, "t"));
    const Table omega = read(f, id, "omega", run_array_expect(attrs, "omega", t.rows)),
                pose = read(f, id, "pose", run_array_expect(attrs, "pose", t.rows));
    const std::size_t stride = std::max<std::size_t>(1, (t.rows + max_points - 1) / max_points);
    if (t.rows == 0 || omega.rows != t.rows || omega.cols == 0) return s.add("samples", 0).str();
    s.add("samples", t.rows).add("t", column_json(t, 0, stride));
    // The head's left wheel and the last car's left wheel (a single car: its two wheels).
    const std::size_t last = omega.cols >= 4 ? omega.cols - 2 : omega.cols - 1;
    const std::vector<std::size_t> wheels = last == 0 ? std::vector<std::size_t>{0} : std::vector<std::size_t>{0, last};
    const double transient = statistics_start(attrs);  // the run's statistics window
    JsonArray names, values, spectra;
    for (std::size_t w : wheels) {
        names.add("car" + std::to_string(w / 2) + (w % 2 ? "_right" : "_left"));
        values.add(column_json(omega, w, stride));
        spectra.add(spectrum_json(t, omega, w, transient, max_points));
    }
    s.add("omega", JsonObject().add("wheels", names).add("values", values));
    s.add("spectrum", JsonObject().add("from", num(transient)).add("wheels", names).add("values", spectra));
    if (pose.rows == t.rows && pose.cols >= 3) {
        const std::size_t cars = pose.cols / 3;
        JsonObject trace;
        trace.add("cars", cars);
        trace.add("head", JsonArray().add(column_json(pose, 0, stride)).add(column_json(pose, 1, stride)));
        trace.add("tail", JsonArray().add(column_json(pose, 3 * (cars - 1), stride)).add(column_json(pose, 3 * (cars - 1) + 1, stride)));
        JsonArray snapshots;
        for (int n = 0; n < 5; ++n) {  // the whole train at five evenly spaced times
            const std::size_t r = (t.rows - 1) * static_cast<std::size_t>(n) / 4;
            JsonArray p;
            for (std::size_t c = 0; c < pose.cols; ++c) p.add(num(pose.at(r, c)));
            snapshots.add(JsonObject().add("t", num(t.v[r])).add("pose", p));
        }
        trace.add("snapshots", snapshots);
        const Table boxes = read(f, id, "box_pose", run_array_expect(attrs, "box_pose", t.rows));
        if (boxes.rows == t.rows && boxes.cols >= 3) {
            JsonArray b;
            for (std::size_t c = 0; c < boxes.cols; ++c) b.add(column_json(boxes, c, stride));
            trace.add("box_pose", b);
        }
        s.add("trace", trace);
    }
    return s.str();
}

}  // namespace snake::report_detail
