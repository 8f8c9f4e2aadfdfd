// One run of a report: its attributes, omega(t) of two wheels with their spectra, and its
// ground trace, as one JSON object (sweeps/report/report.hpp).
#include "classify/spectrum.hpp"
#include "engine/base/format.hpp"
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

/// A number for a picture: 6 significant digits, null for NaN and infinities.
std::string num(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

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

/// Every `stride`-th sample of column c (and the last one) as a JSON array.
std::string column_json(const Table& t, std::size_t c, std::size_t stride) {
    std::string s = "[";
    for (std::size_t r = 0; r < t.rows; r += stride) s += (r ? "," : "") + num(t.at(r, c));
    if (t.rows > 0 && (t.rows - 1) % stride != 0) s += "," + num(t.at(t.rows - 1, c));
    return s + "]";
}

std::string array_json(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + num(v[i]);
    return s + "]";
}

/// The Welch spectrum of column c over the samples at t >= from, at most `max_points` bins
/// (every n-th), or "null" if fewer than 64 samples are left.
std::string spectrum_json(const Table& t, const Table& omega, std::size_t c, double from, std::size_t max_points) {
    std::vector<double> x;
    for (std::size_t r = 0; r < omega.rows; ++r)
        if (t.v[r] >= from) x.push_back(omega.at(r, c));
    if (x.size() < 64 || t.rows < 2) return "null";
    const double dt = t.v[1] - t.v[0];
    const cls::Psd p = cls::welch(x, dt);
    const std::size_t stride = std::max<std::size_t>(1, (p.freq.size() + max_points - 1) / max_points);
    std::vector<double> f, pw;
    for (std::size_t i = 1; i < p.freq.size(); i += stride) {  // bin 0 (the mean) is left out
        f.push_back(p.freq[i]);
        pw.push_back(p.power[i]);
    }
    return "{\"f\":" + array_json(f) + ",\"p\":" + array_json(pw) + "}";
}

}  // namespace

std::string run_json(const out::H5File& f, const std::string& id, const ReportOptions& options) {
    const std::size_t max_points = std::max<std::size_t>(10, options.max_points);
    const out::Attrs attrs = f.attrs("runs/" + id);
    std::string s = "{\"id\":" + json_string(id) + ",\"attrs\":{";
    bool first = true;
    for (const auto& [key, value] : attrs) {
        s += (first ? "" : ",") + json_string(key) + ":" + out::attr_json(value);
        first = false;
    }
    s += "}";
    // every shape checked against the run's record before it is read (sweep_file.hpp)
    const Table t = read(f, id, "t", run_array_expect(attrs, "t"));
    const Table omega = read(f, id, "omega", run_array_expect(attrs, "omega", t.rows)),
                pose = read(f, id, "pose", run_array_expect(attrs, "pose", t.rows));
    const std::size_t stride = std::max<std::size_t>(1, (t.rows + max_points - 1) / max_points);
    if (t.rows == 0 || omega.rows != t.rows || omega.cols == 0) return s + ",\"samples\":0}";
    s += ",\"samples\":" + std::to_string(t.rows) + ",\"t\":" + column_json(t, 0, stride);
    // The head's left wheel and the last car's left wheel (a single car: its two wheels).
    const std::size_t last = omega.cols >= 4 ? omega.cols - 2 : omega.cols - 1;
    const std::vector<std::size_t> wheels = last == 0 ? std::vector<std::size_t>{0} : std::vector<std::size_t>{0, last};
    const double transient = statistics_start(attrs);  // the run's statistics window
    std::string names, values, spectra;
    for (std::size_t w : wheels) {
        const std::size_t car = w / 2;
        names += std::string(names.empty() ? "" : ",") + "\"car" + std::to_string(car) + (w % 2 ? "_right" : "_left") + "\"";
        values += (values.empty() ? "" : ",") + column_json(omega, w, stride);
        spectra += (spectra.empty() ? "" : ",") + spectrum_json(t, omega, w, transient, max_points);
    }
    s += ",\"omega\":{\"wheels\":[" + names + "],\"values\":[" + values + "]}";
    s += ",\"spectrum\":{\"from\":" + num(transient) + ",\"wheels\":[" + names + "],\"values\":[" + spectra + "]}";
    if (pose.rows == t.rows && pose.cols >= 3) {
        const std::size_t cars = pose.cols / 3;
        s += ",\"trace\":{\"cars\":" + std::to_string(cars);
        s += ",\"head\":[" + column_json(pose, 0, stride) + "," + column_json(pose, 1, stride) + "]";
        s += ",\"tail\":[" + column_json(pose, 3 * (cars - 1), stride) + "," + column_json(pose, 3 * (cars - 1) + 1, stride) + "]";
        s += ",\"snapshots\":[";
        for (int n = 0; n < 5; ++n) {  // the whole train at five evenly spaced times
            const std::size_t r = (t.rows - 1) * static_cast<std::size_t>(n) / 4;
            s += std::string(n ? "," : "") + "{\"t\":" + num(t.v[r]) + ",\"pose\":[";
            for (std::size_t c = 0; c < pose.cols; ++c) s += (c ? "," : "") + num(pose.at(r, c));
            s += "]}";
        }
        s += "]";
        const Table boxes = read(f, id, "box_pose", run_array_expect(attrs, "box_pose", t.rows));
        if (boxes.rows == t.rows && boxes.cols >= 3) {
            s += ",\"box_pose\":[";
            for (std::size_t c = 0; c < boxes.cols; ++c) s += (c ? "," : "") + column_json(boxes, c, stride);
            s += "]";
        }
        s += "}";
    }
    return s + "}";
}

}  // namespace snake::report_detail
