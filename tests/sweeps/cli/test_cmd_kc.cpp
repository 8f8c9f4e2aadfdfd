// `snakesweep kc`: JSON, the table of a --vary search (drawn by scripts/plot_kc.py), and
// bad input refused with status 2.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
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
    const std::string plain = run("kc --cars 1" + kQuick + "--no-cycle").out;
    CHECK_THAT(plain, Catch::Contains("k_c(start)  0.") && Catch::Contains("runs from rest"));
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
