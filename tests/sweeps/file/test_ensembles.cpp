// Ensembles of a sweep file: cells of the swept parameters but seed, label counts with Wilson
// intervals (against published values), means and standard errors that leave NaN out.
#include "sweeps/file/ensembles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using snake::Ensembles;
using snake::out::Column;
using snake::out::Row;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Column> columns() {
    return {{"run_id", Column::Type::i64, "", ""}, {"k", Column::Type::f64, "N", ""},
            {"a", Column::Type::f64, "1", ""},      {"seed", Column::Type::f64, "1", ""},
            {"status", Column::Type::str, "", ""},  {"mean_abs_omega", Column::Type::f64, "rad/s", ""},
            {"wall_time", Column::Type::f64, "s", ""}, {"label", Column::Type::str, "", ""},
            {"lyapunov", Column::Type::f64, "1/s", ""}, {"swing_phase", Column::Type::f64, "rad", ""}};
}
Row row(std::int64_t id, double k, double seed, const char* label, double omega, double lyapunov) {
    return {id, k, 1.0, seed, std::string("ok"), omega, 0.5, std::string(label), lyapunov, 0.1};
}
}  // namespace

TEST_CASE("Wilson intervals match the published values and stay inside [0, 1]", "[ensembles]") {
    // Wilson (1927); the values as in Newcombe, Stat. Med. 17 (1998) 857, table I.
    auto w = snake::wilson_interval(7, 10);
    CHECK(w.share == Approx(0.7));
    CHECK(w.low == Approx(0.3968).margin(1e-4));
    CHECK(w.high == Approx(0.8922).margin(1e-4));
    w = snake::wilson_interval(0, 10);
    CHECK(w.low == 0.0);
    CHECK(w.high == Approx(0.2775).margin(1e-4));
    w = snake::wilson_interval(10, 10);
    CHECK(w.low == Approx(0.7225).margin(1e-4));
    CHECK(w.high == 1.0);
    w = snake::wilson_interval(0, 0);
    CHECK((w.low == 0.0 && w.high == 1.0));
}

TEST_CASE("an ensemble groups the runs by the swept parameters but seed and counts every label", "[ensembles]") {
    // k = 1: 3 meandering of 4 (one run's exponent NaN: not computed), k = 2: all chaotic;
    // the rows out of id order, as a merged file may hold them.
    const std::vector<Row> rows = {
        row(4, 2, 0, "chaotic", 30, 0.2),   row(0, 1, 0, "meandering", 10, kNaN), row(1, 1, 1, "meandering", 12, kNaN),
        row(2, 1, 2, "straight", 20, kNaN), row(3, 1, 3, "meandering", 14, kNaN), row(5, 2, 1, "chaotic", 32, 0.4),
    };
    const Ensembles e = snake::find_ensembles(columns(), rows, {"k", "seed"});
    REQUIRE(e.any());
    CHECK(e.axes == std::vector<std::string>{"k"});
    CHECK(e.labelled);
    // physical order, not alphabetical
    CHECK(e.labels == std::vector<std::string>{"straight", "meandering", "chaotic"});
    // averaged: the results, not the wall time nor the phase (an angle)
    CHECK(e.results == std::vector<std::string>{"mean_abs_omega", "lyapunov"});
    REQUIRE(e.cells.size() == 2);
    const auto& c1 = e.cells[0];
    CHECK(c1.cell == std::vector<double>{1});
    CHECK(c1.members == std::vector<std::int64_t>{0, 1, 2, 3});
    CHECK(c1.labels[0].count == 1);
    CHECK(c1.labels[1].count == 3);
    CHECK(c1.labels[2].count == 0);
    CHECK(c1.labels[1].interval.share == Approx(0.75));
    CHECK(c1.results[0].n == 4);
    CHECK(c1.results[0].mean == Approx(14));
    // sample sd of 10, 12, 20, 14 is sqrt(56/3); standard error that over sqrt(4)
    CHECK(c1.results[0].error == Approx(std::sqrt(56.0 / 3) / 2));
    CHECK(c1.results[1].n == 0);
    CHECK(std::isnan(c1.results[1].mean));
    const auto& c2 = e.cells[1];
    CHECK(c2.members == std::vector<std::int64_t>{4, 5});
    CHECK(c2.labels[2].count == 2);
    CHECK(c2.results[1].mean == Approx(0.3));
    CHECK(c2.results[1].error == Approx(0.1));
    CHECK(snake::cell_text(e, c1) == "k 1 N");

    // The table export writes: one row per cell, the columns named by label and result.
    const auto cols = snake::ensemble_columns(e);
    const auto table = snake::ensemble_rows(e);
    REQUIRE(table.size() == 2);
    REQUIRE(table[0].size() == cols.size());
    auto at = [&](const std::string& name) {
        for (std::size_t c = 0; c < cols.size(); ++c)
            if (cols[c].name == name) return c;
        FAIL("no column " << name);
        return cols.size();
    };
    CHECK(std::get<std::int64_t>(table[0][at("members")]) == 4);
    CHECK(std::get<std::int64_t>(table[0][at("count_meandering")]) == 3);
    CHECK(std::get<double>(table[0][at("share_meandering_low")]) == Approx(snake::wilson_interval(3, 4).low));
    CHECK(std::get<double>(table[1][at("lyapunov_mean")]) == Approx(0.3));
    CHECK(std::get<std::int64_t>(table[0][at("lyapunov_n")]) == 0);
    CHECK(cols[at("mean_abs_omega_error")].units == "rad/s");

    const std::string json = snake::ensembles_json(e);
    CHECK_THAT(json, Catch::Contains("{\"cell\": {\"k\": 1}, \"members\": 4, \"runs\": [0, 1, 2, 3], "
                                     "\"labels\": {\"straight\": 1, \"meandering\": 3, \"chaotic\": 0}"));
    CHECK_THAT(json, Catch::Contains("\"lyapunov\": {\"mean\": null, \"error\": null, \"n\": 0}"));
}

TEST_CASE("a sweep without seed among its swept parameters is no ensemble, seed alone is one cell", "[ensembles]") {
    const std::vector<Row> rows = {row(0, 1, 0, "straight", 10, kNaN), row(1, 2, 0, "straight", 20, kNaN)};
    CHECK_FALSE(snake::find_ensembles(columns(), rows, {"k"}).any());
    CHECK_FALSE(snake::find_ensembles(columns(), rows, {}).any());
    const std::vector<Row> seeds = {row(0, 1, 0, "straight", 10, kNaN), row(1, 1, 1, "meandering", 20, kNaN)};
    const Ensembles e = snake::find_ensembles(columns(), seeds, {"seed"});
    REQUIRE(e.cells.size() == 1);
    CHECK(e.cells[0].members.size() == 2);
    CHECK(snake::cell_text(e, e.cells[0]) == "all runs");
}

TEST_CASE("an unlabelled ensemble counts statuses", "[ensembles]") {
    std::vector<Column> cols = columns();
    cols.resize(7);  // no label columns
    std::vector<Row> rows = {row(0, 1, 0, "", 10, 0), row(1, 1, 1, "", 20, 0)};
    for (Row& r : rows) r.resize(7);
    rows[1][4] = std::string("diverged");
    const Ensembles e = snake::find_ensembles(cols, rows, {"k", "seed"});
    CHECK_FALSE(e.labelled);
    CHECK(e.labels == std::vector<std::string>{"ok", "diverged"});
    CHECK(e.cells[0].labels[1].count == 1);
}
