// snakesweep report: the page's files for a sweep and for one simulation, refusal of bad
// input and of a directory that is not a report, and (in headless Chromium, driven by
// tests/sweeps/cli/report_in_browser.py) that the page renders and a click on a cell shows
// that run.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>

namespace {
using snake_test::exists;
using snake_test::slurp;
using snake_test::tmp;

using Result = snake_test::CommandResult;
Result shell(const std::string& cmd) { return snake_test::run_command(cmd, "report"); }
Result snakesweep(const std::string& args) { return shell(std::string(SNAKESWEEP_BIN) + " " + args); }
Result browser(const std::string& args) {
    return shell("/usr/bin/python3 " SNAKESWEEP_SOURCE_DIR "/tests/sweeps/cli/report_in_browser.py " + args);
}

// A labelled 2 x 2 (k, a) sweep of two cars, made once.
const std::string& sweep() {
    static const std::string out = [] {
        const std::string cfg = tmp("report.toml"), h5 = tmp("report.h5");
        std::ofstream(cfg) << "name = \"report\"\n[fixed]\ncars = 2\nduration = 6\ntransient = 2\n"
                              "[vary]\nk = [0.2, 2]\na = [1, 1.5]\n";
        std::remove(h5.c_str());
        REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q").status == 0);
        return h5;
    }();
    return out;
}
// The label of a run in the file, as `export` prints it.
std::string label_of(const std::string& h5, const std::string& run_id) {
    const Result r = snakesweep("export " + h5 + " --json");
    const auto at = r.text().find("\"run_id\": " + run_id + ",");
    REQUIRE(at != std::string::npos);
    const auto l = r.text().find("\"label\": \"", at);
    REQUIRE(l != std::string::npos);
    const auto from = l + 10;
    return r.text().substr(from, r.text().find('"', from) - from);
}
}  // namespace

TEST_CASE("report writes the page, the summary and one data file per run", "[report]") {
    const std::string dir = tmp("rep_files");
    const Result r = snakesweep("report " + sweep() + " -o " + dir + "/");
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.text(), Catch::Contains(dir + "/index.html: 4 runs"));
    for (const char* f : {"index.html", "report.js", "report.css", ".snakesweep-report", "data/summary.js"})
        CHECK(exists(dir + "/" + f));
    const std::string summary = slurp(dir + "/data/summary.js");
    CHECK_THAT(summary, Catch::StartsWith("snakesweepSummary({"));
    CHECK_THAT(summary, Catch::Contains("\"swept\": \"k,a\""));
    CHECK_THAT(summary, Catch::Contains("\"labelled\": true"));
    for (const char* id : {"000000", "000001", "000002", "000003"}) {
        const std::string run = slurp(dir + "/data/run_" + std::string(id) + ".js");
        INFO(id);
        CHECK_THAT(run, Catch::StartsWith("snakesweepRun({\"id\": \"" + std::string(id) + "\""));
        CHECK_THAT(run, Catch::Contains("\"omega\": {\"wheels\": [\"car0_left\", \"car1_left\"]"));
        CHECK_THAT(run, Catch::Contains("\"trace\": {\"cars\": 2"));
        CHECK_THAT(run, Catch::Contains("\"spectrum\": {\"from\": 2"));
    }
    CHECK_FALSE(exists(dir + ".partial"));
    CHECK_THAT(slurp(dir + "/index.html"), Catch::Contains("<script src=\"data/summary.js\">"));
}

TEST_CASE("report strides long series down to --max-points", "[report]") {
    const std::string dir = tmp("rep_points");
    REQUIRE(snakesweep("report " + sweep() + " -o " + dir + " --max-points 50").status == 0);
    const std::string run = slurp(dir + "/data/run_000000.js");
    const auto t = run.find("\"t\": [");
    REQUIRE(t != std::string::npos);
    const std::string ts = run.substr(t, run.find(']', t) - t);
    const auto samples = static_cast<long>(std::count(ts.begin(), ts.end(), ',')) + 1;
    CHECK(samples <= 51);  // every n-th sample and the last one
    CHECK(samples >= 40);
    CHECK(snakesweep("report " + sweep() + " -o " + dir + " --max-points 3").status == 2);
}

TEST_CASE("report refuses bad input and a directory that is not a report and leaves it alone", "[report]") {
    std::ofstream(tmp("rep_not.h5")) << "not hdf5";
    Result r = snakesweep("report " + tmp("rep_not.h5") + " -o " + tmp("rep_bad"));
    CHECK(r.status == 2);
    CHECK_THAT(r.text(), Catch::Contains("snakesweep report: error:"));
    CHECK_FALSE(exists(tmp("rep_bad")));
    CHECK_FALSE(exists(tmp("rep_bad.partial")));
    CHECK(snakesweep("report " + tmp("rep_missing.h5") + " -o " + tmp("rep_bad")).status == 2);
    CHECK(snakesweep("report " + sweep()).status == 2);  // -o is required

    const std::string mine = tmp("rep_mine");
    REQUIRE(shell("mkdir -p " + mine).status == 0);
    std::ofstream(mine + "/notes.txt") << "keep me";
    r = snakesweep("report " + sweep() + " -o " + mine);
    CHECK(r.status == 2);
    CHECK_THAT(r.text(), Catch::Contains("is not a snakesweep report"));
    CHECK(slurp(mine + "/notes.txt") == "keep me");
    CHECK_FALSE(exists(mine + "/index.html"));
    std::ofstream(tmp("rep_file")) << "a file";
    CHECK(snakesweep("report " + sweep() + " -o " + tmp("rep_file")).status == 2);
    CHECK(slurp(tmp("rep_file")) == "a file");
}

TEST_CASE("report replaces an earlier report of its own whole", "[report]") {
    const std::string dir = tmp("rep_again");
    REQUIRE(snakesweep("report " + sweep() + " -o " + dir).status == 0);
    std::ofstream(dir + "/data/run_999999.js") << "stale";
    REQUIRE(snakesweep("report " + sweep() + " -o " + dir).status == 0);
    CHECK_FALSE(exists(dir + "/data/run_999999.js"));
    CHECK(exists(dir + "/data/run_000003.js"));
}

TEST_CASE("the report renders in headless Chromium and a click on a cell shows that run", "[report]") {
    const std::string dir = tmp("rep_browser");
    REQUIRE(snakesweep("report " + sweep() + " -o " + dir).status == 0);
    for (const char* id : {"000003", "000000"}) {
        const std::string label = label_of(sweep(), std::to_string(std::atoi(id)));
        const Result r = browser(dir + " --run " + id + " --label " + label + " --cells 4 --screenshot " +
                                 tmp("rep_" + std::string(id) + ".png"));
        INFO(r.text());
        CHECK(r.status == 0);
        CHECK_THAT(r.text(), Catch::Contains("clicking the cell of run " + std::string(id)));
        CHECK_THAT(r.text(), Catch::Contains("no script error"));
    }
}

TEST_CASE("the report of one simulation with a wall and a box draws its trace in the browser", "[report]") {
    const std::string h5 = tmp("rep_sim.h5"), dir = tmp("rep_sim");
    std::remove(h5.c_str());
    REQUIRE(snakesweep("simulate --cars 2 --k 2 --a 1 --duration 5 --transient 1 --wall -1.2,0,2,1.5708 "
                       "--box 1,0.5,0 -o " + h5).status == 0);
    REQUIRE(snakesweep("report " + h5 + " -o " + dir).status == 0);
    const std::string run = slurp(dir + "/data/run_000000.js");
    CHECK_THAT(run, Catch::Contains("\"box_pose\": [["));
    CHECK_THAT(run, Catch::Contains("\"walls\": [{\"x\": -1.2, \"y\": 0, \"length\": 2, \"angle\": 1.5708"));
    const Result r = browser(dir + " --run 000000 --cells 1 --screenshot " + tmp("rep_sim.png"));
    INFO(r.text());
    CHECK(r.status == 0);
}

TEST_CASE("the browser check fails on a page that does not show the run", "[report]") {
    // The checker itself can fail: a page whose run data are missing must not pass.
    const std::string dir = tmp("rep_broken");
    REQUIRE(snakesweep("report " + sweep() + " -o " + dir).status == 0);
    std::remove((dir + "/data/run_000002.js").c_str());
    // the page is local: what it shows, it shows within a second; 3 s for what it never will
    const Result r = browser(dir + " --run 000002 --timeout 3 --screenshot " + tmp("rep_broken.png"));
    INFO(r.text());
    CHECK(r.status == 1);
    CHECK_THAT(r.text(), Catch::Contains("FAIL"));
}

TEST_CASE("the report of an ensemble draws each cell's label shares and lists its members", "[report]") {
    const std::string cfg = tmp("rep_ens.toml"), h5 = tmp("rep_ens.h5"), dir = tmp("rep_ens");
    std::ofstream(cfg) << "name = \"ens\"\n[fixed]\ncars = 2\nduration = 4\ntransient = 2\n"
                          "[vary]\nk = [0.2, 2]\nseed = [0, 1, 2]\n";
    std::remove(h5.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q").status == 0);
    REQUIRE(snakesweep("report " + h5 + " -o " + dir).status == 0);
    const std::string summary = slurp(dir + "/data/summary.js");
    CHECK_THAT(summary, Catch::Contains(", \"ensembles\": [{\"cell\": {\"k\": 0.2}, \"members\": 3, \"runs\": [0, 1, 2]"));
    // seed is no axis of the diagram: 2 cells of 3 runs each; run 4 is a member of the second
    const Result r = browser(dir + " --run 000004 --members 3 --cells 2 --screenshot " + tmp("rep_ens.png"));
    INFO(r.text());
    CHECK(r.status == 0);
    CHECK_THAT(r.text(), Catch::Contains("the cell shows the shares"));
    CHECK_THAT(r.text(), Catch::Contains("#run=4 shows run 000004"));
    CHECK_THAT(r.text(), Catch::Contains("There is no run 987654 in this file."));
}
