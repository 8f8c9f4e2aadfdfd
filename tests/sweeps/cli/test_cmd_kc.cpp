// `snakesweep kc`: JSON, the table of a --vary search (drawn by scripts/plot_kc.py), and
// bad input refused with status 2.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace {
using snake_test::slurp;
using snake_test::tmp;

using Result = snake_test::CommandResult;
Result run(const std::string& args) { return snake_test::run_snakesweep(args, "kc"); }
const std::string kQuick = " --a 1 --k-hi 1 --tol 0.02 --trial 20 --settle 16 --window 8 --step 0.05 ";
}  // namespace

TEST_CASE("kc --json gives both critical values with their criterion", "[cli][kc]") {
    const auto r = run("kc --cars 1" + kQuick + "--no-cycle --json");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("[") && Catch::Contains("\"start\": {\"value\": 0."));
    CHECK_THAT(r.out, Catch::Contains("\"cycle\": {\"value\": null") && Catch::Contains("\"note\": \"not searched\""));
    CHECK_THAT(r.out, Catch::Contains("\"criterion\": {\"moving_omega\": 2, \"horizon_s\": 60, \"hold\": 0.9, \"window_s\": 8, \"trial_s\": 20"));
    CHECK_THAT(r.out, Catch::Contains("\"units\": {\"value\": \"N\", \"below\": \"N\", \"above\": \"N\", \"simulated_s\": \"s\", "
                                      "\"moving_omega\": \"rad/s\""));
    // where the search stands, on standard error as run's progress is: each bisection round
    CHECK_THAT(r.err, Catch::Contains("snakesweep kc: k_c(start), round 1: 1 of 1 case narrowing, widest bracket 0.25 N") &&
                          Catch::Contains("all brackets within tol 0.02 N; "));
    const auto plain = run("kc --cars 1" + kQuick + "--no-cycle -q");
    CHECK_THAT(plain.out, Catch::Contains("k_c(start)  0.") && Catch::Contains("runs from rest"));
    CHECK(plain.err.find("snakesweep kc:") == std::string::npos);  // -q: no progress
    // the varied parameter's unit too; the continuation's steps are reported
    const auto varied = run("kc" + kQuick + "--vary cars=1 --json");
    CHECK_THAT(varied.out, Catch::Contains("\"units\": {\"cars\": \"1\", \"value\": \"N\""));
    CHECK_THAT(varied.err, Catch::Contains("k_c(cycle), continuation step 1: 1 of 1 case descending, at k = ") &&
                               Catch::Contains("k_c(cycle), round 1: "));
}

TEST_CASE("kc --vary writes one row per value and plot_kc.py draws it", "[cli][kc]") {
    const std::string table = tmp("kc_cars.tsv"), png = tmp("kc_cars.png");
    std::remove(table.c_str());
    const auto r = run("kc" + kQuick + "--no-cycle --vary cars=1,2 -o " + table);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string text = slurp(table);
    CHECK_THAT(text, Catch::Contains("# snakesweep kc ") && Catch::Contains("\ncars\tstart_below\tstart_above\t"));
    CHECK_THAT(text, Catch::Contains("\n1\t0.") && Catch::Contains("\n2\t0."));
    const std::string plot = "/usr/bin/python3 " SNAKESWEEP_SOURCE_DIR "/scripts/plot_kc.py " + table + " -o " + png +
                             " > " + tmp("plot.txt") + " 2>&1";
    const int raw = std::system(plot.c_str());
    INFO(slurp(tmp("plot.txt")));
    REQUIRE(WIFEXITED(raw));
    REQUIRE(WEXITSTATUS(raw) == 0);
    CHECK(snake_test::exists(png));
    const std::string said = slurp(tmp("plot.txt"));
    const auto at = said.find(": ", said.find(png));
    REQUIRE(at != std::string::npos);
    CHECK(std::stoi(said.substr(at + 2)) > 20);  // not blank: points, bars, text, legend
    // its input checked: a file of another kind gives one line and status 2
    const int bad = std::system(("/usr/bin/python3 " SNAKESWEEP_SOURCE_DIR "/scripts/plot_kc.py " + tmp("kc_err.txt") +
                                 " -o " + png + " > /dev/null 2>&1").c_str());
    CHECK(WEXITSTATUS(bad) == 2);
}

TEST_CASE("kc refuses --k and --duration and a bad --vary with status 2", "[cli][kc]") {
    for (const char* args : {"kc --k 1", "kc --duration 10", "kc --vary k=1,2", "kc --vary bogus=1",
                                    "kc --vary cars=1,x", "kc --vary cars=0", "kc --tol -1", "kc --window 100"}) {
        INFO(args);
        const auto r = run(std::string(args));
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("error"));
    }
}

TEST_CASE("the table's first line is the whole command line and re-runs to the same table", "[cli][kc]") {
    // Recorded from CLI11's own record of the parse: every option given and every default,
    // so that no flag is left out (sweeps/cli/command_record.hpp).
    const std::string a = tmp("kc_record_a.tsv"), b = tmp("kc_record_b.tsv");
    std::remove(a.c_str());
    std::remove(b.c_str());
    REQUIRE(run("kc --cars 1" + kQuick + "--no-cycle --moving-omega 1.5 --threads 2 -o " + a).status == 0);
    const std::string text = slurp(a);
    const std::string line = text.substr(2, text.find('\n') - 2);
    CHECK_THAT(line, Catch::StartsWith("snakesweep kc --cars 1 "));
    CHECK_THAT(line, Catch::Contains(" --moving-omega 1.5") && Catch::Contains(" --no-cycle") &&
                         Catch::Contains(" --horizon 60") && Catch::Contains(" --hold 0.9"));
    CHECK_THAT(line, !Catch::Contains("--threads") && !Catch::Contains(" -o "));
    REQUIRE(run(line.substr(std::string("snakesweep ").size()) + " -o " + b).status == 0);
    CHECK(slurp(b) == text);
}

TEST_CASE("kc --write-expect then --check passes at once and the JUnit report is one a consumer reads", "[cli][kc][kc_check]") {
    const std::string expect = tmp("kc_expect.toml"), xml = tmp("kc_check.xml");
    std::remove(expect.c_str());
    std::remove(xml.c_str());
    const auto w = run("kc --cars 1" + kQuick + "--write-expect " + expect);
    INFO(w.out << w.err);
    REQUIRE(w.status == 0);
    const std::string text = slurp(expect);
    CHECK_THAT(text, Catch::StartsWith("# k_c expectations written by snakesweep ") && Catch::Contains("\n[[case]]\nname = \"kc\"\n"));
    CHECK_THAT(text, Catch::Contains("\ncars = 1\n") && Catch::Contains("\ntol = 0.02\n") && Catch::Contains("\nstart = [0."));
    CHECK(run("kc --cars 1" + kQuick + "--write-expect " + expect).status == 2);  // exists: --force
    const auto c = run("kc --check " + expect + " --junit " + xml);
    INFO(c.out << c.err);
    CHECK(c.status == 0);
    CHECK_THAT(c.out, Catch::StartsWith("PASS  kc  start 0.") && Catch::Contains("kc --check: 1 of 1 cases hold"));
    // the report as a consumer reads it (junitparser, Debian's python3-junitparser) and as XML
    const std::string py = tmp("junit_check.py");
    std::ofstream(py) << "import sys, xml.etree.ElementTree as ET\nfrom junitparser import JUnitXml\n"
                         "ET.parse(sys.argv[1])\nx = JUnitXml.fromfile(sys.argv[1])\n"
                         "cases = [c for s in x for c in s]\n"
                         "fails = sum(1 for c in cases if not c.is_passed)\n"
                         "props = {p.name: p.value for s in x for p in s.properties()}\n"
                         "print(len(cases), fails, x.failures, props['program'], len(props['config_hash']))\n";
    const auto p = snake_test::run_command("/usr/bin/python3 " + py + " " + xml);
    INFO(p.out << p.err);
    CHECK(p.out == "1 0 0 snakesweep 16\n");
    // the same brackets whatever the threads (only the timings differ)
    const std::regex timing("\"seconds\": [0-9.e+-]+");
    const std::string one = std::regex_replace(run("kc --check " + expect + " --json --threads 1").out, timing, "");
    const std::string two = std::regex_replace(run("kc --check " + expect + " --json --threads 2").out, timing, "");
    CHECK_THAT(one, Catch::Contains("\"below\": 0."));
    CHECK(one == two);
}

TEST_CASE("kc --check: a case out of its interval exits 1 naming it with the measured and expected values", "[cli][kc][kc_check]") {
    const std::string expect = tmp("kc_fail.toml"), xml = tmp("kc_fail.xml");
    std::remove(xml.c_str());
    std::ofstream(expect) << "[[case]]\nname = \"one car\"\ncars = 1\na = 1\nk_hi = 1\ntol = 0.02\ntrial = 20\nwindow = 8\n"
                             "start = [0.6, 0.7]\n\n[[case]]\nname = \"wide\"\ncars = 1\na = 1\nk_hi = 1\ntol = 0.02\n"
                             "trial = 20\nwindow = 8\nstart = [0, 1]\n";
    const auto r = run("kc --check " + expect + " --junit " + xml);
    INFO(r.out << r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.out, Catch::Contains("FAIL  one car  start 0.") && Catch::Contains("expected in [0.6, 0.7] N"));
    CHECK_THAT(r.out, Catch::Contains("PASS  wide  ") && Catch::Contains("kc --check: 1 of 2 cases hold"));
    CHECK_THAT(slurp(xml), Catch::Contains("failures=\"1\"") && Catch::Contains("<failure message=\"k_c(start) 0."));
    const auto only = run("kc --check " + expect + " --only wide --json");
    CHECK(only.status == 0);
    CHECK_THAT(only.out, Catch::Contains("\"cases\": 1, \"failed\": 0") && Catch::Contains("\"name\": \"wide\""));
    // bad input: status 2, file:line
    CHECK(run("kc --check " + expect + " --only wid").status == 2);
    CHECK_THAT(run("kc --check " + expect + " --only wid").err, Catch::Contains("did you mean 'wide'?"));
    const std::string bad = tmp("kc_bad.toml");
    std::ofstream(bad) << "[[case]]\nname = \"x\"\ncars = 1\nstrat = [0.1, 0.2]\n";
    const auto b = run("kc --check " + bad);
    CHECK(b.status == 2);
    CHECK_THAT(b.err, Catch::Contains(bad + ":4: key 'case[0].strat': unknown key; did you mean 'start'?"));
    CHECK(run("kc --check " + tmp("no_such_file.toml")).status == 2);
    CHECK(run("kc --cars 1 --junit " + xml).status == 2);  // --junit goes with --check
}

TEST_CASE("the example expectations hold: the paper's k_c of the reference train", "[cli][kc][kc_check][slow]") {
    const auto r = run("kc --check " + std::string(SNAKESWEEP_SOURCE_DIR) + "/sweeps/examples/kc_expect.toml");
    INFO(r.out << r.err);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("kc --check: 3 of 3 cases hold"));
}
