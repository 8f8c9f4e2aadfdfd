// `snakesweep continuation`: its table there and back (drawn by scripts/plot_continuation.py),
// a config with [continuation], the recorded end of every case (--record, --record-h5) as runs
// that classify and the plots read, and bad input refused with status 2.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include "output/h5_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {
using snake_test::slurp;
using snake_test::tmp;

using Result = snake_test::CommandResult;
Result run(const std::string& args) { return snake_test::run_snakesweep(args, "continuation"); }
}  // namespace

TEST_CASE("continuation writes its table there and back and plot_continuation.py draws it", "[cli][continuation]") {
    const std::string table = tmp("profile.tsv"), png = tmp("profile.png");
    std::remove(table.c_str());
    const auto r = run("continuation --cars 1 --a 1 --parameter slope --from 0 --to 0.04 --step 0.02 --warmup 20 "
                       "--settle 10 --window 5 --vary k=1,2 -o " + table);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string text = slurp(table);
    CHECK_THAT(text, Catch::Contains("\nk\tslope\tleg\ttime\tmean_abs_omega\tv_slope\tspeed\tdiverged\n"));
    CHECK(std::count(text.begin(), text.end(), '\n') == 4 + 2 * 5);  // 3 comments (the units line too) + header, 5 rows per case
    CHECK_THAT(text, Catch::Contains("\n2\t0.04\tout\t") && Catch::Contains("\n2\t0\tback\t60\t"));
    const int raw = std::system(("/usr/bin/python3 " SNAKESWEEP_SOURCE_DIR "/scripts/plot_continuation.py " + table +
                                 " -o " + png + " > " + tmp("plot.txt") + " 2>&1").c_str());
    const std::string said = slurp(tmp("plot.txt"));
    INFO(said);
    REQUIRE(WEXITSTATUS(raw) == 0);
    const auto at = said.find(": ", said.find(png));
    REQUIRE(at != std::string::npos);
    CHECK(std::stoi(said.substr(at + 2)) > 20);
    CHECK(run("continuation --parameter cars").status == 2);
    CHECK(run("continuation --slope 0.1").status == 2);  // the ramped parameter given as a flag
    const int bad = std::system(("/usr/bin/python3 " SNAKESWEEP_SOURCE_DIR "/scripts/plot_continuation.py " +
                                 tmp("kc_err.txt") + " -o " + png + " > /dev/null 2>&1").c_str());
    CHECK(WEXITSTATUS(bad) == 2);
}

TEST_CASE("a config with [continuation] gives the same continuation as the flags and run refuses it", "[cli][continuation]") {
    const std::string cfg = tmp("cont.toml"), a = tmp("cont_config.tsv"), b = tmp("cont_flags.tsv");
    std::ofstream(cfg) << "[fixed]\ncars = 1\na = 1\n[vary]\nk = [1, 2]\n[continuation]\nparameter = \"slope\"\n"
                          "values = {from = 0, to = 0.04, step = 0.02}\nwarmup = 20\nsettle = 10\nwindow = 5\n";
    REQUIRE(run("continuation " + cfg + " -o " + a).status == 0);
    REQUIRE(run("continuation --cars 1 --a 1 --parameter slope --from 0 --to 0.04 --step 0.02 --warmup 20 --settle 10 "
                "--window 5 --vary k=1,2 -o " + b).status == 0);
    auto rows = [](const std::string& text) { return text.substr(text.find("\nk\t")); };  // past the comments
    CHECK(rows(slurp(a)) == rows(slurp(b)));
    const auto r = run("run " + cfg + " -o " + tmp("cont.h5"));
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("has a [continuation]: run it with snakesweep continuation"));
    CHECK(run("continuation " + cfg + " --cars 2").status == 2);  // the config gives the train
}

TEST_CASE("continuation --record keeps the last value and writes each case as a run that classify labels", "[cli][continuation]") {
    const std::string h5 = tmp("cont_record.h5");
    std::remove(h5.c_str());
    const std::string ramp = "continuation --cars 1 --a 1 --parameter k --from 2 --to 1.5 --step 0.5 --one-way --warmup 20 "
                             "--settle 10 --window 5 --vary slope=0,0.01 ";
    const auto r = run(ramp + "--record 4 --record-h5 " + h5);
    INFO(r.err);
    REQUIRE(r.status == 0);
    REQUIRE(run("classify " + h5).status == 0);
    const auto info = run("info " + h5 + " --json");
    CHECK_THAT(info.out, Catch::Contains("\"finished\": 2") && Catch::Contains("\"complete\": true") &&
                              Catch::Contains("\"labelled\": true"));
    const auto f = snake::out::H5File::open(h5, false);
    for (const char* id : {"000000", "000001"}) {
        INFO("run " << id);
        const std::string g = std::string("runs/") + id;
        const auto a = f.attrs(g);
        auto number = [&](const char* name) { return std::get<double>(a.at(name)); };
        CHECK_THAT(std::get<std::string>(a.at("continuation")),
                   Catch::Contains("reached by continuation: --parameter k --from 2 --to 1.5") &&
                       Catch::Contains("recorded 4 s at k = 1.5"));
        CHECK(number("k") == 1.5);                  // the spec at the last value
        CHECK(number("transient") == 30);           // the ramp: 20 s warm-up, 10 s at k = 1.5
        CHECK(number("duration") == 34);
        CHECK(number("stats.mean_abs_omega") > 5);  // still rolling after the ramp
        const std::vector<double> t = f.read_array(g + "/t");
        REQUIRE(!t.empty());
        CHECK(t.front() == Approx(30));             // recorded from the end of the ramp
        CHECK(t.back() == Approx(34));
    }
    CHECK(run(ramp + "--record 4").status == 2);                  // the two go together
    CHECK(run(ramp + "--record-h5 " + tmp("x.h5")).status == 2);
    const auto again = run(ramp + "--record 4 --record-h5 " + h5);  // no overwrite without --force
    CHECK(again.status == 2);
    CHECK_THAT(again.err, Catch::Contains("exists"));
}
