// snakesweep classify: labels written into /summary; with --multivariate also the label from
// all wheel speeds and joint yaws together (classify/labels/multivariate.hpp).
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sys/wait.h>

namespace {
using snake_test::slurp;
using snake_test::tmp;
int snakesweep(const std::string& args) { return snake_test::run_snakesweep(args, "classify").status; }
struct Column {
    std::vector<std::string> text;
    std::vector<double> number;
};
Column column(const std::string& h5, const std::string& name) {
    const snake::out::H5File f = snake::out::H5File::open(h5, false);
    const auto cols = f.summary_columns();
    std::size_t c = cols.size();
    for (std::size_t i = 0; i < cols.size(); ++i)
        if (cols[i].name == name) c = i;
    REQUIRE(c < cols.size());
    Column out;
    for (const auto& row : f.read_summary()) {
        if (const auto* s = std::get_if<std::string>(&row[c])) out.text.push_back(*s);
        if (const auto* d = std::get_if<double>(&row[c])) out.number.push_back(*d);
        if (const auto* i = std::get_if<std::int64_t>(&row[c])) out.number.push_back(static_cast<double>(*i));
    }
    return out;
}
}  // namespace

TEST_CASE("classify --multivariate labels the moving runs from all wheels and joints together", "[cli][classify]") {
    const std::string cfg = tmp("mv.toml"), h5 = tmp("mv.h5");
    std::ofstream(cfg) << "[fixed]\ncars = 2\nduration = 30\ntransient = 10\n[vary]\nk = [0.2, 2]\n";
    std::remove(h5.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q") == 0);
    // the default labels leave the multivariate columns empty
    CHECK(column(h5, "mv_label").text == std::vector<std::string>{"", ""});
    CHECK(std::isnan(column(h5, "mv_lyapunov").number[0]));
    REQUIRE(snakesweep("classify " + h5 + " --multivariate") == 0);
    INFO(slurp(tmp("classify_err.txt")));
    const auto label = column(h5, "label").text, mv = column(h5, "mv_label").text;
    const auto coordinates = column(h5, "mv_coordinates").number;
    REQUIRE(label.size() == 2);
    CHECK(label[0] == "stationary");
    CHECK(mv[0] == "");                  // a train at rest is not embedded
    CHECK(coordinates[0] == 0);
    CHECK(label[1] != "stationary");
    CHECK_FALSE(mv[1].empty());          // 4 wheels and 1 joint: at least 5 coordinates
    CHECK(coordinates[1] >= 5);
    INFO("moving run: " << label[1] << ", multivariate " << mv[1]);
    CHECK((mv[1] == "periodic" || mv[1] == "quasiperiodic" || mv[1] == "chaotic" || mv[1] == "noise" || mv[1] == "undetermined"));
    // labelling again without the flag empties them again (re-runnable, one set of columns)
    REQUIRE(snakesweep("classify " + h5) == 0);
    CHECK(column(h5, "mv_label").text == std::vector<std::string>{"", ""});
}

TEST_CASE("[classify] multivariate = true makes run label from all wheels and joints too", "[cli][classify]") {
    const std::string cfg = tmp("mvcfg.toml"), h5 = tmp("mvcfg.h5");
    std::ofstream(cfg) << "[fixed]\ncars = 2\nduration = 30\ntransient = 10\n[vary]\nk = [0.2, 2]\n[classify]\nmultivariate = true\n";
    std::remove(h5.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q") == 0);
    const auto mv = column(h5, "mv_label").text;
    REQUIRE(mv.size() == 2);
    CHECK(mv[0] == "");            // at rest: not embedded
    CHECK_FALSE(mv[1].empty());    // the moving run got its multivariate label from run itself
    CHECK(column(h5, "mv_coordinates").number[1] >= 5);
}

TEST_CASE("what was not computed is NaN in /summary, null in export --json and n/a in the report", "[cli][classify]") {
    // One run of each mode (5 cars, 80 s): stationary (k = 0.2), straight (a = 1.5, k = 0.2),
    // meandering (k = 0.8), chaotic (k = 5). A 0 would read as a measured zero exponent or
    // a 0 Hz line.
    const std::string cfg = tmp("modes4.toml"), h5 = tmp("modes4.h5"), report = tmp("modes4_report");
    std::ofstream(cfg) << "[fixed]\ncars = 5\nduration = 80\ntransient = 40\nrecord_rate = 100\n"
                          "[[zip]]\nk = [0.2, 0.2, 0.8, 5.0]\na = [1.0, 1.5, 1.0, 1.0]\n";
    std::remove(h5.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q") == 0);
    const auto label = column(h5, "label").text;
    REQUIRE(label == std::vector<std::string>{"stationary", "straight", "meandering", "chaotic"});
    // labelling again says what it wrote, counted by label in physical order
    const auto again = snake_test::run_snakesweep("classify " + h5, "classify_counts");
    CHECK(again.status == 0);
    CHECK_THAT(again.err, Catch::Contains("4 runs labelled in " + h5 + ": stationary 1, straight 1, meandering 1, chaotic 1"));  // physical order
    const auto nan = [](double v) { return std::isnan(v); };
    const auto ly = column(h5, "lyapunov").number, k01 = column(h5, "k01").number,
               sync = column(h5, "lr_sync").number, swing = column(h5, "swing_freq").number,
               phase = column(h5, "swing_phase").number, dom = column(h5, "dominant_freq").number,
               entropy = column(h5, "spectral_entropy").number;
    // stationary: no swing, no 0-1 test, no exponent
    CHECK(nan(ly[0]));
    CHECK(nan(k01[0]));
    CHECK(nan(sync[0]));
    CHECK(nan(swing[0]));
    CHECK(nan(phase[0]));
    CHECK(std::isfinite(entropy[0]));
    // straight: synchronized wheels measured, no 0-1 test, no exponent, no swing line
    CHECK(std::isfinite(sync[1]));
    CHECK(nan(k01[1]));
    CHECK(nan(ly[1]));
    CHECK(nan(swing[1]));
    CHECK(dom[1] > 0);
    // meandering: a swing line, the 0-1 test, no exponent
    CHECK(swing[2] > 0);
    CHECK(std::isfinite(phase[2]));
    CHECK(std::isfinite(k01[2]));
    CHECK(nan(ly[2]));
    // chaotic: the exponent a number only where resolved; no 0 Hz line
    CHECK(std::isfinite(k01[3]));
    CHECK((nan(ly[3]) || ly[3] > 0));
    CHECK((nan(dom[3]) || dom[3] > 0));
    for (const auto* col : {&ly, &k01, &sync, &swing, &phase, &dom})
        for (double v : *col) CHECK(v != 0.0);
    // export: null in JSON, nan in CSV
    const auto json = snake_test::run_snakesweep("export " + h5 + " --json", "classify");
    REQUIRE(json.status == 0);
    CHECK_THAT(json.out, Catch::Contains("\"lyapunov\": null") && !Catch::Contains("\"lyapunov\": 0,"));
    // the report's data: the stationary run's row holds null where the file holds NaN (the
    // page shows null as n/a, report.js fmt)
    REQUIRE(snakesweep("report " + h5 + " -o " + report) == 0);
    const std::string js = slurp(report + "/data/summary.js");
    const auto rows = js.find("\"rows\": [");
    REQUIRE(rows != std::string::npos);
    const std::string first_row = js.substr(rows, js.find(']', rows + 12) - rows);
    CHECK_THAT(first_row, Catch::Contains("null"));
    CHECK_THAT(first_row, !Catch::Contains("nan"));
}

TEST_CASE("classify refuses thresholds outside what they can mean", "[cli][classify]") {
    // a negative sync ratio would make every moving run irregular; a share above 1 never finds a swing
    for (const char* bad : {"--sync-ratio -1", "--still-omega -1", "--swing-share 2", "--oscillating-ratio 1.5", "--sync-ratio nan",
                            "--still-omega inf"}) {
        const auto r = snake_test::run_snakesweep("classify " + tmp("none.h5") + " " + bad, "classify");
        INFO(bad << ": " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(std::string(bad).substr(0, std::string(bad).find(' '))));
    }
}
