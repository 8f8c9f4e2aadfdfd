#include "sweeps/file/ensembles.hpp"

#include "base/json.hpp"
#include "classify/labels/label.hpp"
#include "base/format.hpp"
#include "engine/parameters.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace snake {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double number(const out::AttrValue& v) {
    if (const double* d = std::get_if<double>(&v)) return *d;
    if (const std::int64_t* n = std::get_if<std::int64_t>(&v)) return static_cast<double>(*n);
    return kNaN;
}

/// Rank of a label (or status) word in physical order; words of no known kind after them.
int rank(const std::string& word, bool labelled) {
    if (labelled) {
        cls::RobotLabel l{};
        return cls::robot_label_from_string(word, l) ? static_cast<int>(l) : 100;
    }
    return word == "ok" ? 0 : word == "diverged" ? 1 : word == "error" ? 2 : 100;
}

/// A number column that is a result of a run worth averaging over an ensemble: not a
/// parameter, not a setting of the run (its window, where it stopped), its wall time or an angle (a phase's
/// mean needs a circular mean).
bool averaged(const out::Column& c) {
    if (c.type != out::Column::Type::f64) return false;
    if (c.name == "stat_window" || c.name == "stat_from" || c.name == "stopped_at" || c.name == "wall_time" ||
        c.name == "swing_phase")
        return false;
    for (const ParamInfo& p : parameter_table())
        if (c.name == p.name) return false;
    return true;
}

EnsembleCell::Mean mean_of(const std::vector<double>& values) {
    EnsembleCell::Mean m;
    double sum = 0;
    for (double v : values)
        if (std::isfinite(v)) {
            sum += v;
            ++m.n;
        }
    m.mean = m.n ? sum / static_cast<double>(m.n) : kNaN;
    if (m.n < 2) {
        m.error = kNaN;
        return m;
    }
    double ss = 0;
    for (double v : values)
        if (std::isfinite(v)) ss += (v - m.mean) * (v - m.mean);
    m.error = std::sqrt(ss / static_cast<double>(m.n - 1) / static_cast<double>(m.n));
    return m;
}

std::string shown_units(const std::string& u) { return u.empty() || u == "1" ? "" : " " + u; }

}  // namespace

ShareInterval wilson_interval(std::size_t k, std::size_t n, double z) {
    ShareInterval s;
    if (n == 0) return s;
    const double N = static_cast<double>(n), p = static_cast<double>(k) / N, z2 = z * z;
    const double centre = (p + z2 / (2 * N)) / (1 + z2 / N);
    const double half = z / (1 + z2 / N) * std::sqrt(p * (1 - p) / N + z2 / (4 * N * N));
    s.share = p;
    s.low = k == 0 ? 0.0 : std::max(0.0, centre - half);  // exactly 0 and 1 at the ends, not rounded near them
    s.high = k == n ? 1.0 : std::min(1.0, centre + half);
    return s;
}

Ensembles find_ensembles(const std::vector<out::Column>& cols, const std::vector<out::Row>& rows,
                         const std::vector<std::string>& swept) {
    Ensembles e;
    const std::size_t id_col = column_index(cols, "run_id");
    if (std::find(swept.begin(), swept.end(), "seed") == swept.end() || id_col == cols.size() ||
        column_index(cols, "seed") == cols.size())
        return e;
    std::vector<std::size_t> axis_cols;
    for (const std::string& name : swept) {
        const std::size_t c = column_index(cols, name);
        if (name == "seed" || c == cols.size() || cols[c].type == out::Column::Type::str) continue;
        e.axes.push_back(name);
        e.axis_units.push_back(cols[c].units);
        axis_cols.push_back(c);
    }
    std::size_t label_col = column_index(cols, "label");
    e.labelled = label_col != cols.size();
    if (!e.labelled) label_col = column_index(cols, "status");
    std::vector<std::size_t> result_cols;
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (averaged(cols[c])) {
            e.results.push_back(cols[c].name);
            e.result_units.push_back(cols[c].units);
            result_cols.push_back(c);
        }

    // The rows in run-id order (the config's grid order), grouped by their cell.
    std::vector<std::size_t> order(rows.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return number(rows[a][id_col]) < number(rows[b][id_col]); });
    std::map<std::vector<double>, std::size_t> cell_of;
    std::vector<std::vector<std::size_t>> cell_rows;
    for (std::size_t r : order) {
        std::vector<double> key;
        for (std::size_t c : axis_cols) key.push_back(number(rows[r][c]));
        const auto [it, added] = cell_of.emplace(key, e.cells.size());
        if (added) {
            e.cells.emplace_back();
            e.cells.back().cell = key;
            cell_rows.emplace_back();
        }
        cell_rows[it->second].push_back(r);
        e.cells[it->second].members.push_back(static_cast<std::int64_t>(number(rows[r][id_col])));
    }
    auto word = [&](std::size_t r) {
        const std::string* s = label_col < cols.size() ? std::get_if<std::string>(&rows[r][label_col]) : nullptr;
        return s ? *s : std::string();
    };
    for (std::size_t r = 0; r < rows.size(); ++r)
        if (std::find(e.labels.begin(), e.labels.end(), word(r)) == e.labels.end()) e.labels.push_back(word(r));
    std::stable_sort(e.labels.begin(), e.labels.end(), [&](const std::string& a, const std::string& b) {
        const int ra = rank(a, e.labelled), rb = rank(b, e.labelled);
        return ra != rb ? ra < rb : a < b;
    });
    for (std::size_t k = 0; k < e.cells.size(); ++k) {
        EnsembleCell& cell = e.cells[k];
        const std::size_t n = cell_rows[k].size();
        for (const std::string& l : e.labels) {
            EnsembleCell::Share s;
            for (std::size_t r : cell_rows[k]) s.count += word(r) == l;
            s.interval = wilson_interval(s.count, n);
            cell.labels.push_back(s);
        }
        for (std::size_t c : result_cols) {
            std::vector<double> v;
            for (std::size_t r : cell_rows[k]) v.push_back(number(rows[r][c]));
            cell.results.push_back(mean_of(v));
        }
    }
    return e;
}

std::string cell_text(const Ensembles& e, const EnsembleCell& c) {
    if (e.axes.empty()) return "all runs";
    std::string s;
    for (std::size_t a = 0; a < e.axes.size(); ++a)
        s += (a ? ", " : "") + e.axes[a] + " " + exact(c.cell[a]) + shown_units(e.axis_units[a]);
    return s;
}

std::string ensembles_json(const Ensembles& e) {
    JsonArray cells;
    for (const EnsembleCell& c : e.cells) {
        JsonObject cell, counts, shares, results;
        for (std::size_t a = 0; a < e.axes.size(); ++a) cell.add(e.axes[a], c.cell[a]);
        for (std::size_t l = 0; l < e.labels.size(); ++l) {
            const EnsembleCell::Share& sh = c.labels[l];
            counts.add(e.labels[l], sh.count);
            shares.add(e.labels[l],
                       JsonObject().add("share", sh.interval.share).add("low", sh.interval.low).add("high", sh.interval.high));
        }
        for (std::size_t r = 0; r < e.results.size(); ++r) {
            const EnsembleCell::Mean& m = c.results[r];
            results.add(e.results[r], JsonObject().add("mean", m.mean).add("error", m.error).add("n", m.n));
        }
        std::vector<long long> runs(c.members.begin(), c.members.end());
        cells.add(JsonObject()
                      .add("cell", cell)
                      .add("members", c.members.size())
                      .add("runs", runs)
                      .add(e.labelled ? "labels" : "statuses", counts)
                      .add("shares", shares)
                      .add("results", results));
    }
    return cells.str();
}

std::vector<out::Column> ensemble_columns(const Ensembles& e) {
    using out::Column;
    std::vector<Column> cols;
    for (std::size_t a = 0; a < e.axes.size(); ++a)
        cols.push_back({e.axes[a], Column::Type::f64, e.axis_units[a], "the cell's value of " + e.axes[a]});
    cols.push_back({"members", Column::Type::i64, "", "runs of the cell (its seeds)"});
    const std::string of = e.labelled ? "label" : "status";
    for (const std::string& l : e.labels) {
        cols.push_back({"count_" + l, Column::Type::i64, "", "members whose " + of + " is " + l});
        cols.push_back({"share_" + l, Column::Type::f64, "1", "their share of the members"});
        cols.push_back({"share_" + l + "_low", Column::Type::f64, "1", "the share's Wilson 95 % interval, low end"});
        cols.push_back({"share_" + l + "_high", Column::Type::f64, "1", "the share's Wilson 95 % interval, high end"});
    }
    for (std::size_t r = 0; r < e.results.size(); ++r) {
        cols.push_back({e.results[r] + "_mean", Column::Type::f64, e.result_units[r],
                        "mean of " + e.results[r] + " over the members where it is a number"});
        cols.push_back({e.results[r] + "_error", Column::Type::f64, e.result_units[r], "its standard error (NaN for n < 2)"});
        cols.push_back({e.results[r] + "_n", Column::Type::i64, "", "members where " + e.results[r] + " is a number"});
    }
    return cols;
}

std::vector<out::Row> ensemble_rows(const Ensembles& e) {
    std::vector<out::Row> rows;
    for (const EnsembleCell& c : e.cells) {
        out::Row r;
        auto number = [&r](double v) { r.emplace_back(std::in_place_type<double>, v); };
        auto count = [&r](std::size_t n) { r.emplace_back(std::in_place_type<std::int64_t>, static_cast<std::int64_t>(n)); };
        for (double v : c.cell) number(v);
        count(c.members.size());
        for (const EnsembleCell::Share& s : c.labels) {
            count(s.count);
            number(s.interval.share);
            number(s.interval.low);
            number(s.interval.high);
        }
        for (const EnsembleCell::Mean& m : c.results) {
            number(m.mean);
            number(m.error);
            count(m.n);
        }
        rows.push_back(std::move(r));
    }
    return rows;
}

}  // namespace snake
