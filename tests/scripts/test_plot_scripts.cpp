// The plotting scripts render a small file made here to a picture that is not blank (their
// count of distinct colours), and refuse bad input with one line and exit status 2.
#include <catch2/catch.hpp>

#include "tests/command.hpp"
#include "tests/support/line_server.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace {
using snake_test::slurp;
using snake_test::tmp;

using Result = snake_test::CommandResult;
std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }
Result shell(const std::string& cmd) { return snake_test::run_command(cmd, "script"); }
// One figure script at a time through tests/scripts/script_batch.py --serve, started at the
// first call and ended with this process (the end of its input): numpy, matplotlib and PIL
// imported once, each script in a fresh forked child, as `/usr/bin/python3 SCRIPT ARGS` runs it.
Result script(const std::string& name, const std::string& args) {
    // the scripts read sweep files with the module this build made (plot_common.import_snakesweep)
    static snake_test::LineServer server({"/usr/bin/python3", SNAKESWEEP_SOURCE_DIR "/tests/scripts/script_batch.py", "--serve"}, {});
    const std::string out = tmp("script_out.txt"), err = tmp("script_err.txt");
    std::string answer;
    const bool answered = server.ask(SNAKESWEEP_SOURCE_DIR "/scripts/" + name + "\tBUILD_DIR=" SNAKESWEEP_BINARY_DIR "\t" + args +
                                         "\t" + out + "\t" + err,
                                     answer);
    return {answered ? std::atoi(answer.c_str()) : -1, slurp(out), slurp(err)};  // -1: the server died
}
// Many script invocations at once (tests/scripts/script_batch.py: third-party modules imported
// once, each invocation in a fresh forked child): {script path, environment words, arguments}.
struct Invocation {
    std::string script, env, args;
};
std::vector<Result> scripts_batch(const std::vector<Invocation>& runs, const std::string& tag) {
    const std::string batch = tmp(tag + ".batch"), prefix = tmp(tag);
    {
        std::ofstream f(batch);
        for (const Invocation& r : runs) f << r.script << '\t' << r.env << '\t' << r.args << '\n';
    }
    const Result all = shell("/usr/bin/python3 " SNAKESWEEP_SOURCE_DIR "/tests/scripts/script_batch.py " + batch + " " + prefix);
    INFO(all.text());
    REQUIRE(all.status == 0);
    std::ifstream statuses(prefix + ".status");
    std::vector<Result> out;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        int status = -1;
        statuses >> status;
        const std::string n = prefix + "_" + std::to_string(i);
        out.push_back({status, slurp(n + ".out"), slurp(n + ".err")});
    }
    return out;
}
// The count the script printed for its picture.
int colours(const Result& r) {
    const auto at = r.text().rfind(": ", r.text().find(" distinct colours"));
    return at == std::string::npos ? -1 : std::atoi(r.text().c_str() + at + 2);
}
// A labelled 2 x 2 (k, a) sweep of one car, made once.
const std::string& sweep() {
    static const std::string out = [] {
        const std::string cfg = tmp("plots.toml"), h5 = tmp("plots.h5");
        std::ofstream(cfg) << "name = \"plots\"\n[fixed]\ncars = 2\nduration = 6\ntransient = 2\n[vary]\nk = [0.2, 2]\na = [1, 1.5]\n";
        std::remove(h5.c_str());
        REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + h5 + " -q").status == 0);
        return h5;
    }();
    return out;
}
}  // namespace

TEST_CASE("the phase diagram draws labels with a legend or a value with contours as PNG and SVG", "[scripts]") {
    for (const std::string& args : {"--x k --y a -o " + tmp("pd.png"), "--x k --y a --value mean_abs_omega --contour mean_speed -o " + tmp("pd2.png"),
                                    "--x k --y a -o " + tmp("pd.svg")}) {
        INFO(args);
        const auto r = script("plot_phase_diagram.py", sweep() + " " + args);
        INFO(r.text());
        REQUIRE(r.status == 0);
        CHECK(colours(r) > 30);
    }
    CHECK(snake_test::exists(tmp("pd.svg")));
    CHECK_THAT(slurp(tmp("pd.svg")), Catch::Contains("<svg"));
    // contours along the cells' edges, not cutting diagonally through cells: a 2 x 2 grid whose
    // right column is above the level has one vertical line at the middle edge (x = 1); a jump
    // across two levels is one line labelled with both
    const std::string probe =
        "import sys; sys.path.insert(0, '" SNAKESWEEP_SOURCE_DIR "/scripts'); import numpy as np; "
        "import matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt; import plot_phase_diagram as p; "
        "fig, ax = plt.subplots(); e = np.array([0.0, 1.0, 2.0]); "
        "print(p.cell_contours(ax, e, e, np.array([[0.0, 1.0], [0.0, 1.0]]), [0.5]), "
        "sorted({tuple(map(tuple, s)) for s in ax.collections[0].get_segments()})); "
        "fig, ax = plt.subplots(); print(p.cell_contours(ax, e, e[:2], np.array([[0.0, 3.0]]), [1, 2]), "
        "len(ax.collections), [t.get_text() for t in ax.texts])";
    const auto lines_on_edges = shell("/usr/bin/python3 -c \"" + probe + "\"");
    INFO(lines_on_edges.text());
    CHECK(lines_on_edges.out == "[0.5] [((1.0, 0.0), (1.0, 1.0)), ((1.0, 1.0), (1.0, 2.0))]\n[1, 2] 1 ['1, 2']\n");
}

TEST_CASE("the phase diagram marks k_c from a table of snakesweep kc", "[scripts]") {
    const std::string table = tmp("kc_a.tsv");
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " kc --cars 2 --k-hi 1 --tol 0.05 --trial 20 --window 8 --no-cycle "
                  "--vary a=1,1.5 -o " + table).status == 0);
    const auto r = script("plot_phase_diagram.py", sweep() + " --x k --y a --kc " + table + " -o " + tmp("pd_kc.png"));
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK(colours(r) > 30);
    CHECK(script("plot_phase_diagram.py", sweep() + " --x a --y k --kc " + table + " -o " + tmp("x.png")).status == 2);
}

TEST_CASE("plot_series and plot_run draw a run", "[scripts]") {
    auto r = script("plot_series.py", sweep() + " --run 000003 --run 000001 --wheels 0,-2 -o " + tmp("series.png"));
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK(colours(r) > 30);
    r = script("plot_run.py", sweep() + " --run 000003 --last 3 -o " + tmp("run.png"));
    REQUIRE(r.status == 0);
    CHECK(colours(r) > 30);
}

TEST_CASE("the scripts refuse bad input with one line and exit status 2", "[scripts]") {
    std::ofstream(tmp("not.h5")) << "not hdf5";
    const std::string no = tmp("no.png");
    for (const auto& [name, args] : std::vector<std::pair<std::string, std::string>>{
             {"plot_phase_diagram.py", tmp("not.h5") + " -o " + no},
             {"plot_phase_diagram.py", sweep() + " --x k --y nope -o " + no},
             {"plot_series.py", sweep() + " --run 424242 -o " + no},
             {"plot_series.py", sweep() + " --wheels 0,99 -o " + no},
             {"plot_series.py", sweep() + " --dataset t -o " + no},
             {"plot_run.py", tmp("does_not_exist.h5") + " -o " + no},
             {"plot_kc.py", sweep() + " -o " + no},
             {"plot_continuation.py", tmp("not.h5") + " -o " + no}}) {
        INFO(name << " " << args);
        const auto r = script(name, args);
        CHECK(r.status == 2);
        CHECK(lines(r.text()) == 1);
        CHECK_THAT(r.text(), !Catch::Contains("Traceback"));
    }
    CHECK_FALSE(snake_test::exists(no));
}

TEST_CASE("reproduce.sh makes a figure of the report quickly and refuses bad options", "[scripts]") {
    const std::string out = tmp("reproduction");
    const Result r = shell("SNAKESWEEP_BIN=" SNAKESWEEP_BIN " bash " SNAKESWEEP_SOURCE_DIR
                           "/scripts/reproduce.sh --quick --only 5 --out " + out);
    INFO(r.text());
    CHECK(r.status == 0);
    CHECK(std::ifstream(out + "/hetero.png").good());
    CHECK(std::ifstream(out + "/hetero_all_sub.h5").good());
    const Result bad = shell("bash " SNAKESWEEP_SOURCE_DIR "/scripts/reproduce.sh --fast");
    CHECK(bad.status == 2);
    CHECK_THAT(bad.text(), Catch::Contains("unknown option --fast"));
    CHECK(shell("bash " SNAKESWEEP_SOURCE_DIR "/scripts/reproduce.sh --only 7").status == 2);
}

TEST_CASE("an adaptive diagram is drawn on its full grid and beside the full sweep", "[scripts]") {
    const std::string grid = "[fixed]\ncars = 1\nduration = 4\ntransient = 2\n[vary]\na = [0.6, 1.0, 1.4]\n"
                             "k = {from = 0.1, to = 1.3, step = 0.3}\n";
    const std::string ca = tmp("ad_plot.toml"), cf = tmp("full_plot.toml"), ha = tmp("ad_plot.h5"), hf = tmp("full_plot.h5");
    std::ofstream(ca) << grid << "[adaptive]\nlevels = 1\n";
    std::ofstream(cf) << grid;
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + ca + " -o " + ha + " -q --force").status == 0);
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cf + " -o " + hf + " -q --force").status == 0);
    const Result one = script("plot_phase_diagram.py", ha + " --x k --y a -o " + tmp("ad_plot.png"));
    INFO(one.text());
    CHECK(one.status == 0);
    CHECK(colours(one) > 3);
    const Result both = script("plot_adaptive_vs_full.py", ha + " " + hf + " -o " + tmp("ad_vs_full.png"));
    INFO(both.text());
    CHECK(both.status == 0);
    CHECK_THAT(both.text(), Catch::Contains("full 15 runs") && Catch::Contains("cells filled wrong"));
    CHECK(colours(both) > 3);
    // on screen and in one column, nothing cut or covered; the axes named with units
    for (const char* size : {"screen", "one-column"}) {
        const Result laid = shell("SNAKESWEEP_FIGURE_CHECK=1 BUILD_DIR=" SNAKESWEEP_BINARY_DIR " /usr/bin/python3 "
                                  SNAKESWEEP_SOURCE_DIR "/scripts/plot_adaptive_vs_full.py " + ha + " " + hf +
                                  " --size " + size + " --format svg -o " + tmp("ad_vs_full.svg"));
        INFO(size << ": " << laid.text());
        CHECK(laid.status == 0);
        CHECK_THAT(slurp(tmp("ad_vs_full.svg")), Catch::Contains("rod constant k [N]"));
    }
    // the two the wrong way round: the "full" one has holes
    const Result swapped = script("plot_adaptive_vs_full.py", hf + " " + ha + " -o " + tmp("x.png"));
    CHECK(swapped.status == 2);
    CHECK_THAT(swapped.text(), Catch::Contains("does not cover its grid"));
}

TEST_CASE("the figure scripts, the report, info and export read a file of format 1 as one of today", "[scripts][format1]") {
    // tests/data/sweep_format1.h5 (snakesweep 0.1.0): an adaptive (a, k) grid with a wall, a box
    // and a per-car list, its arrays as text attributes; copied, as classify rewrites it
    const std::string old = tmp("format1_copy.h5");
    std::filesystem::remove_all(tmp("format1_report"));
    REQUIRE(shell("cp " SNAKESWEEP_SOURCE_DIR "/tests/data/sweep_format1.h5 " + old).status == 0);
    const Result diagram = script("plot_phase_diagram.py", old + " --x k --y a -o " + tmp("format1_phase.png"));
    INFO(diagram.text());
    CHECK(diagram.status == 0);
    CHECK(colours(diagram) > 3);
    const Result series = script("plot_series.py", old + " --run 000000 -o " + tmp("format1_series.png"));
    INFO(series.text());
    CHECK(series.status == 0);
    for (const auto& [name, args] : std::vector<std::pair<std::string, std::string>>{
             {"plot_run.py", " --run 000000 -o " + tmp("format1_run.png")},
             {"plot_trace.py", " --run 000000 -o " + tmp("format1_trace.png")},  // its wall and box from the text attributes
             {"animate.py", " --run 000000 --fps 5 -o " + tmp("format1_anim.gif")}}) {
        const Result r = script(name, old + args);
        INFO(name << ": " << r.text());
        CHECK(r.status == 0);
    }
    const Result example = script("read_sweep_example.py", old + " --run 000000");
    INFO(example.text());
    CHECK(example.status == 0);
    CHECK_THAT(example.text(), Catch::Contains("format 1"));
    const Result info = shell(std::string(SNAKESWEEP_BIN) + " info " + old);
    CHECK_THAT(info.text(), Catch::Contains("format 1"));
    CHECK(shell(std::string(SNAKESWEEP_BIN) + " export " + old + " --csv").status == 0);
    CHECK(shell(std::string(SNAKESWEEP_BIN) + " classify " + old).status == 0);
    const Result report = shell(std::string(SNAKESWEEP_BIN) + " report " + old + " -o " + tmp("format1_report"));
    INFO(report.text());
    CHECK(report.status == 0);
    // the report's data carries the run's wall and box as tables, from the text attributes
    const std::string run = slurp(tmp("format1_report") + "/data/run_000000.js");
    CHECK_THAT(run, Catch::Contains("\"walls\": [{\"x\": 2, \"y\": 0, \"length\": 1"));
    CHECK_THAT(run, Catch::Contains("\"boxes\": [{\"x\": -1, \"y\": 0.5"));
}

TEST_CASE("plot_trace draws the ground trace with the cars and a box and a ramp and refuses a run without poses", "[scripts]") {
    const std::string h5 = tmp("trace.h5"), png = tmp("trace.png");
    std::remove(h5.c_str());
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " simulate --cars 3 --k 2 --duration 6 --box 0.6,0,0 --wall 2,0,4,1.5708 -q -o " +
                  h5).status == 0);
    const Result r = script("plot_trace.py", h5 + " --at 1,3,5 -o " + png);
    INFO(r.text());
    CHECK(r.status == 0);
    CHECK(colours(r) > 20);
    CHECK(script("plot_trace.py", h5 + " --at x -o " + png).status == 2);
    CHECK(script("plot_trace.py", h5 + " --run 000009 -o " + png).status == 2);
    const Result none = script("plot_trace.py", tmp("no_such.h5") + " -o " + png);
    CHECK(none.status == 2);
    // a ramp ahead: the ground's height shaded under the trace
    const std::string ramp = tmp("trace_ramp.h5"), ramp_png = tmp("trace_ramp.png");
    std::remove(ramp.c_str());
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " simulate --cars 3 --k 2 --duration 6 --ramp 0.5,0,0.3,0.05 -q -o " + ramp)
                .status == 0);
    const Result shaded = script("plot_trace.py", ramp + " -o " + ramp_png);
    INFO(shaded.text());
    CHECK(shaded.status == 0);
    CHECK(colours(shaded) > colours(r));
    // a path long against the train (one car, 30 s: about 90 m): the cars drawn to scale in
    // panels under the trace, not as dots on it; a short path keeps them on it
    const std::string long_run = tmp("trace_long.h5");
    std::remove(long_run.c_str());
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " simulate --cars 1 --k 2 --duration 30 -q -o " + long_run).status == 0);
    const Result panels = script("plot_trace.py", long_run + " -o " + tmp("trace_long.png"));
    INFO(panels.text());
    CHECK(panels.status == 0);
    CHECK_THAT(panels.text(), Catch::Contains("the train drawn in 5 panels"));
    CHECK_THAT(r.text(), !Catch::Contains("panels"));
    CHECK_THAT(script("plot_trace.py", long_run + " --snapshots off -o " + tmp("trace_long.png")).text(), !Catch::Contains("panels"));
}

TEST_CASE("animate writes a GIF of a run seen from above and refuses bad input", "[scripts]") {
    const std::string h5 = tmp("movie.h5"), gif = tmp("movie.gif");
    std::remove(h5.c_str());
    std::remove(gif.c_str());
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " simulate --cars 2 --k 2 --duration 3 --box 0.5,0.3,0 -q -o " + h5).status == 0);
    const Result r = script("animate.py", h5 + " --speed 1 --fps 5 --from 1 --to 3 -o " + gif);
    INFO(r.text());
    CHECK(r.status == 0);
    CHECK_THAT(r.text(), Catch::Contains("11 frames"));  // 2 s at 5 frames per second, both ends
    std::ifstream in(gif, std::ios::binary);
    char magic[6] = {};
    in.read(magic, 6);
    CHECK(std::string(magic, 6) == "GIF89a");
    CHECK(script("animate.py", h5 + " --from 2 --to 1 -o " + gif).status == 2);
    CHECK(script("animate.py", h5 + " -o " + tmp("movie.avi")).status == 2);
    CHECK(script("animate.py", h5 + " --speed 0 -o " + gif).status == 2);
}

TEST_CASE("animate writes an MP4 with the set-up's ffmpeg", "[scripts]") {
    const std::string h5 = tmp("movie_mp4.h5"), mp4 = tmp("movie.mp4");
    std::remove(h5.c_str());
    std::remove(mp4.c_str());
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " simulate --cars 2 --k 2 --duration 2 -q -o " + h5).status == 0);
    const Result r = script("animate.py", h5 + " --fps 5 -o " + mp4);
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.text(), Catch::Contains("11 frames"));
    // An MP4 (ISO base media file): a box of type "ftyp" first; ffprobe reads its video stream back.
    std::ifstream in(mp4, std::ios::binary);
    char head[8] = {};
    in.read(head, 8);
    CHECK(std::string(head + 4, 4) == "ftyp");
    const Result probe = shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                               "-of csv=p=0 " + mp4);
    INFO(probe.text());
    CHECK(probe.status == 0);
    CHECK(std::atoi(probe.text().c_str()) == 11);
}

TEST_CASE("the pandas and xarray example of docs/python.md reads a sweep", "[scripts]") {
    const auto r = script("read_sweep_example.py", sweep() + " --run 000003");
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.text(), Catch::Contains("summary: 4 runs x "));
    CHECK_THAT(r.text(), Catch::Contains("swept: k, a"));
    CHECK_THAT(r.text(), Catch::Contains("runs per label"));
    CHECK_THAT(r.text(), Catch::Contains("mean |omega| as xarray: dims {'k': 2, 'a': 2}"));
    CHECK_THAT(r.text(), Catch::Contains("run 000003 (k = 2, a = 1.5): omega {'t': "));
    CHECK_THAT(r.text(), Catch::Contains("car1_right"));
    CHECK(script("read_sweep_example.py", sweep() + " --run 999999").status == 2);
    std::ofstream(tmp("not_sweep.h5")) << "text";
    CHECK(script("read_sweep_example.py", tmp("not_sweep.h5")).status == 2);
}

TEST_CASE("plot_wheel draws a portrait and a bifurcation diagram and refuses the wrong table", "[scripts]") {
    const std::string portrait = tmp("wheel_portrait.csv"), diagram = tmp("wheel_diagram.csv");
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " wheel portrait --a 0.95 --k 15 -o " + portrait).status == 0);
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " wheel bifurcations --a 1.5 -o " + diagram).status == 0);
    Result r = script("plot_wheel.py", "portrait " + portrait + " -o " + tmp("wheel_portrait.png"));
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK(colours(r) > 30);
    r = script("plot_wheel.py", "diagram " + diagram + " -o " + tmp("wheel_diagram.svg"));
    REQUIRE(r.status == 0);
    // the k axis from the branches (librating from k_H = 1.84, rotating 4.68 .. 6.08), not the
    // search's 0.01 .. 100, and the rest line in the legend
    CHECK_THAT(r.text(), Catch::Contains("k axis 1.25 .. 6.71 (the cycles found)"));
    CHECK_THAT(slurp(tmp("wheel_diagram.svg")), Catch::Contains("rest (omega = 0), stable"));
    CHECK_THAT(slurp(tmp("wheel_diagram.svg")), Catch::Contains("<svg"));
    r = script("plot_wheel.py", "diagram " + portrait + " -o " + tmp("x.png"));
    CHECK(r.status == 2);
    CHECK_THAT(r.text(), Catch::Contains("is not a table of `snakesweep wheel bifurcations -o`"));
    CHECK(lines(r.text()) == 1);
    CHECK(script("plot_wheel.py", "portrait " + tmp("no_such.csv") + " -o " + tmp("x.png")).status == 2);
    CHECK(script("plot_wheel.py", "portrait " + portrait + " -o " + tmp("x.jpg")).status == 2);
}

TEST_CASE("kc_climb finds the largest grade each k climbs and k_c of each grade from continuation tables", "[scripts]") {
    const std::string up = tmp("climb.tsv"), down = tmp("climb_down.tsv"), out = tmp("kc_slope.tsv"), png = tmp("kc_slope.png");
    const char* header = "# snakesweep continuation (made by hand for the test)\n# warm-up ...\n"
                         "k\tslope\tleg\ttime\tmean_abs_omega\tv_slope\tspeed\tdiverged\n";
    std::ofstream f(up);
    f << header;
    // k = 0.5 climbs the flat only (at 1 % it runs across the slope); k = 1 up to 1 % (turned
    // at 2 %; climbing again at 3 % does not count); k = 2 all four grades; k = 3 runs towards
    // -x on the flat, so its climb is in the table of negated grades
    // (on the flat its forward speed is only a third of its planar speed: that is enough there)
    const char* rows[] = {"0.5\t0\tout\t120\t28\t0.5\t1.5\t0", "0.5\t0.01\tout\t180\t30\t0.15\t1.0\t0",
                          "1\t0\tout\t120\t31\t1.2\t1.25\t0",   "1\t0.01\tout\t180\t31\t1.0\t1.1\t0",
                          "1\t0.02\tout\t240\t33\t-0.6\t0.9\t0", "1\t0.03\tout\t300\t33\t0.5\t0.6\t0",
                          "2\t0\tout\t120\t30\t0.9\t0.9\t0",    "2\t0.01\tout\t180\t30\t0.9\t0.9\t0",
                          "2\t0.02\tout\t240\t30\t0.7\t0.8\t0",  "2\t0.03\tout\t300\t30\t0.2\t0.3\t0",
                          "2\t0.02\tback\t360\t30\t-0.9\t0.9\t0", "3\t0\tout\t120\t40\t-1.0\t1.0\t0",
                          "3\t0.01\tout\t180\t40\t-1.1\t1.1\t0"};
    for (const char* r : rows) f << r << "\n";
    f.close();
    std::ofstream g(down);
    g << header << "3\t0\tout\t120\t40\t-1.0\t1.0\t0\n3\t-0.01\tout\t180\t40\t-0.9\t1.0\t0\n"
      << "3\t-0.02\tout\t240\t40\t0.5\t1.0\t0\n1\t0\tout\t120\t31\t1.2\t1.25\t0\n";
    g.close();
    const Result r = script("kc_climb.py", up + " " + down + " -o " + out + " --figure " + png);
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK(colours(r) > 10);
    const std::string t = slurp(out);
    CHECK_THAT(t, Catch::Contains("\nk\tclimbs_to\tturned_at\tuphill\n0.5\t0\t0.01\t+x\n1\t0.01\t0.02\t+x\n"
                                  "2\t0.03\tnan\t+x\n3\t0.01\t0.02\t-x\n"));
    CHECK_THAT(t, Catch::Contains("\ngrade\tkc_below\tkc_above\tfail_above\n0\tnan\t0.5\t-\n0.01\t0.5\t1\t-\n"
                                  "0.02\t1\t2\t3\n0.03\t1\t2\t3\n"));
    // without the table of negated grades k = 3 climbs nothing (it runs downhill)
    REQUIRE(script("kc_climb.py", up + " -o " + out).status == 0);
    CHECK_THAT(slurp(out), Catch::Contains("\n3\tnan\t0\t+x\n"));
    CHECK(script("kc_climb.py", tmp("kc_err.txt") + " -o " + out).status == 2);
}

TEST_CASE("the fidelity table judges a multistable row by its ensemble: within 5 % or twice the standard error", "[scripts]") {
    const std::string oracle = tmp("ens_oracle.tsv"), ours = tmp("ens_ours.tsv");
    auto table = [](const std::string& path, const std::vector<std::pair<std::string, std::vector<double>>>& rows) {
        std::ofstream f(path);
        f << "case\tmember\tmean_abs_omega\tmode\tyaw_freq\tcommand\n";
        for (const auto& [c, ws] : rows)
            for (std::size_t m = 0; m < ws.size(); ++m) f << c << "\t" << m << "\t" << ws[m] << "\tsnaking\t3\thand-made\n";
    };
    // k1.5: one state in both (agree); k3: the replica splits between 38.5 and 51, every member
    // here is in the fast state: 11 % apart, but five draws of the replica's mix allow 13 %
    // (agree, the states differ); k5: 14 % apart with little spread (miss)
    table(oracle, {{"k1.5", {27.6, 27.6, 27.6, 27.6, 27.6}}, {"k3", {38.5, 51, 51, 38.5, 51}}, {"k5", {52, 53, 54, 53, 52}}});
    table(ours, {{"k1.5", {27.7, 27.7, 27.7, 27.7, 27.7}}, {"k3", {51, 51, 51, 51, 51}}, {"k5", {60, 61, 60, 61, 60}}});
    const Result r = shell("cd " SNAKESWEEP_SOURCE_DIR "/scripts/fidelity && /usr/bin/python3 -c \"import fidelity_table as f; "
                           "print(chr(10).join(f.ensemble_table(f.read_members('" + oracle + "'), f.read_members('" + ours + "'))))\"");
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.text(), Catch::Contains("| k1.5 | 27.6, 27.6, 27.6, 27.6, 27.6 | 27.7, 27.7, 27.7, 27.7, 27.7 | 27.60 | 27.70 | +0.4 % | +-5.0 % | the same | agree |"));
    CHECK_THAT(r.text(), Catch::Contains("| k3 | 38.5, 51.0, 51.0, 38.5, 51.0 | 51.0, 51.0, 51.0, 51.0, 51.0 | 46.00 | 51.00 | +10.9 % | +-13.3 % | differ | agree |"));
    CHECK_THAT(r.text(), Catch::Contains("| k5 |"));
    CHECK_THAT(r.text(), Catch::Contains("| **miss** |"));
    CHECK_THAT(r.text(), Catch::Contains("Multistable rows that miss (ensemble means apart by more than allowed): 1 of 5: k5."));
}

TEST_CASE("the wide ensembles count the members in the upper state and test the shares against the replica's", "[scripts]") {
    const std::string oracle = tmp("wide_oracle.tsv"), ours = tmp("wide_ours.tsv"), md = tmp("wide.md");
    {
        std::ofstream f(oracle);
        f << "case\tmember\tmean_abs_omega\tkickW\tcommand\n";
        for (int m = 0; m < 20; ++m) f << "k1.5\t" << m << "\t27.5\t0\thand-made\n";
        for (int m = 0; m < 20; ++m) f << "k3\t" << m << "\t" << (m < 8 ? 38.5 : 51.5) << "\t0\thand-made\n";
        for (int m = 0; m < 20; ++m) f << "k5\t" << m << "\t" << (m < 10 ? 52 : 60) << "\t" << 0.001 * m << "\thand-made\n";
        // negative kicks: the mirror image of its positive partner is not another draw (left
        // out); one that went elsewhere is (kept)
        f << "k5\t20\t60\t-0.019\thand-made\n";
        f << "k5\t21\t52\t-0.018\thand-made\n";
    }
    {
        std::ofstream f(ours);
        f << "setting\tcase\tmember\tmean_abs_omega\tcommand\n";
        // k1.5: 3 of 20 in a state the replica never reached; k3: one state only
        for (int m = 0; m < 20; ++m) f << "mine\tk1.5\t" << m << "\t" << (m < 3 ? 38.5 : 27.5) << "\thand-made\n";
        for (int m = 0; m < 20; ++m) f << "mine\tk3\t" << m << "\t51.5\thand-made\n";
        for (int m = 0; m < 20; ++m) f << "mine\tk5\t" << m << "\t52\thand-made\n";
    }
    const Result r = script("fidelity/wide_ensemble.py", "compare --cases k1.5,k3,k5 --oracle-tsv " + oracle +
                                                              " --snakesweep-tsv " + ours + " --out-md " + md);
    INFO(r.text());
    REQUIRE(r.status == 0);
    const std::string text = slurp(md);
    // k1.5 and k3 at their borders (UPPER); Wilson intervals; Fisher's exact test, two-sided
    CHECK_THAT(text, Catch::Contains("| k1.5 | replica | " ) && Catch::Contains("| 27.50 | - | > 33.0 | 0/20 (0.00-0.16) | - |"));
    CHECK_THAT(text, Catch::Contains("| k1.5 | mine | ") && Catch::Contains("| > 33.0 | 3/20 (0.05-0.36) | 0.23 |"));
    // k3: 8 of 20 low in the replica, none here: p = C(20,8) C(20,0) / C(40,8) x 2 sides
    CHECK_THAT(text, Catch::Contains("| k3 | replica | ") && Catch::Contains("| > 45.0 | 12/20 (0.39-0.78) | - |"));
    CHECK_THAT(text, Catch::Contains("| k3 | mine | ") && Catch::Contains("| > 45.0 | 20/20 (0.84-1.00) | 0.00 |"));
    // the means: 51.5 against 46.3, Welch's interval with the replica's variance alone (19 dof)
    CHECK_THAT(text, Catch::Contains("| 51.50 | +11.2 % (+4.6 to +17.8) | > 45.0 |"));
    // k5 has no border: the middle of the widest gap (56.0); the mirror image is not counted
    CHECK_THAT(text, Catch::Contains("| k5 | replica | ") && Catch::Contains("| > 56.0 | 10/21 (0.28-0.68) | - |"));
    CHECK_THAT(text, Catch::Contains("| k5 | mine | ") && Catch::Contains("| > 56.0 | 0/20 (0.00-0.16) | 0.00 |"));
    CHECK(script("fidelity/wide_ensemble.py", "compare --cases nosuch --oracle-tsv " + oracle + " --snakesweep-tsv " + ours).status != 0);
}

TEST_CASE("the phase diagram's axes are true ones with short labels and units", "[scripts]") {
    const std::string probe =
        "import sys; sys.path.insert(0, '" SNAKESWEEP_SOURCE_DIR "/scripts'); import plot_phase_diagram as p; "
        "print(p.spacing([0.5, 1, 1.5, 2]), p.spacing([0.2, 0.4, 0.8, 1.6]), p.spacing([0.3, 1, 3, 6])); "
        "print(p.axis_label('k', {'k': 'N'}, {'k': 'rod constant k'}), '|', p.axis_label('a', {'a': '1'}, {'a': 'neuron gain a'})); "
        "print(' '.join('%.4g' % e for e in p.edges([0.2, 0.4, 0.8, 1.6]))); "
        "print(' '.join('%.4g' % e for e in p.edges([0.5, 1, 1.5])))";
    const auto r = shell("/usr/bin/python3 -c \"" + probe + "\"");
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::StartsWith("linear log uneven\n"));
    CHECK_THAT(r.out, Catch::Contains("rod constant k [N] | neuron gain a\n"));  // dimensionless: no [1]
    CHECK_THAT(r.out, Catch::Contains("0.1414 0.2828 0.5657 1.131 2.263\n"));    // geometric midpoints
    CHECK_THAT(r.out, Catch::Contains("0.25 0.75 1.25 1.75\n"));
    // the drawn figure: a log x axis for log-spaced k, the short labels, --title and --xlabel
    const std::string cfg = tmp("axes.toml"), h5 = tmp("axes.h5"), svg = tmp("axes.svg");
    std::ofstream(cfg) << "[fixed]\ncars = 1\nduration = 2\ntransient = 1\n[vary]\na = [1, 1.5]\nk = [0.2, 0.4, 0.8, 1.6]\n";
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + h5 + " -q --force").status == 0);
    const std::string log_probe = "import sys; sys.argv = ['x', '" + h5 + "', '-o', '" + svg + "', '--title', 'My title', '--ylabel', 'gain']; "
        "sys.path.insert(0, '" SNAKESWEEP_SOURCE_DIR "/scripts'); import matplotlib.pyplot as plt; import plot_phase_diagram as p; "
        "saved = []; p.save_figure = lambda fig, a, who: saved.append(fig); p.main(); ax = saved[0].axes[0]; "
        "print(ax.get_xscale(), ax.get_yscale(), '|', ax.get_xlabel(), '|', ax.get_ylabel(), '|', ax.get_title())";
    const auto d = shell("BUILD_DIR=" SNAKESWEEP_BINARY_DIR " /usr/bin/python3 -c \"" + log_probe + "\"");
    INFO(d.text());
    REQUIRE(d.status == 0);
    CHECK_THAT(d.out, Catch::Contains("log linear | rod constant k [N] | gain | My title"));
}

TEST_CASE("every figure script writes PNG, SVG or PDF at a paper's column width", "[scripts]") {
    // PDF by the suffix or by --format; one column at 300 dpi: 3.4 in = 1020 pixels wide.
    Result r = script("plot_phase_diagram.py", sweep() + " -o " + tmp("fmt.pdf"));
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(slurp(tmp("fmt.pdf")), Catch::StartsWith("%PDF"));
    // TrueType (Type 42) fonts embedded, no Type 3 (journals refuse those)
    CHECK_THAT(slurp(tmp("fmt.pdf")), (Catch::Contains("/TrueType") || Catch::Contains("/CIDFontType2")) && !Catch::Contains("/Type3"));
    // PNG at 300 dpi at the screen size too (the pHYs chunk: 11811 pixels per metre)
    r = script("plot_phase_diagram.py", sweep() + " -o " + tmp("fmt_screen.png"));
    REQUIRE(r.status == 0);
    const auto dpi = shell("/usr/bin/python3 -c \"from PIL import Image; print(round(Image.open('" + tmp("fmt_screen.png") +
                           "').info['dpi'][0]))\"");
    CHECK(dpi.out == "300\n");
    r = script("plot_phase_diagram.py", sweep() + " --format svg -o " + tmp("fmt_noext"));
    REQUIRE(r.status == 0);
    CHECK_THAT(slurp(tmp("fmt_noext")), Catch::Contains("<svg"));
    r = script("plot_phase_diagram.py", sweep() + " --size one-column -o " + tmp("fmt_col.png"));
    REQUIRE(r.status == 0);
    const std::string png = slurp(tmp("fmt_col.png"));
    REQUIRE(png.size() > 24);
    const auto u = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(png[i])); };
    const unsigned width = (u(16) << 24) | (u(17) << 16) | (u(18) << 8) | u(19);  // the IHDR chunk
    CHECK(width == 1020);
    // a name that says another format than --format, or a format no script writes: refused
    r = script("plot_phase_diagram.py", sweep() + " --format pdf -o " + tmp("fmt_bad.png"));
    CHECK(r.status == 2);
    CHECK_THAT(r.text(), Catch::Contains("the name says png, --format says pdf"));
    CHECK(script("plot_phase_diagram.py", sweep() + " -o " + tmp("fmt_bad.jpg")).status == 2);
    // the same options on the other scripts
    CHECK(script("plot_run.py", sweep() + " --run 000003 --last 3 --size two-column -o " + tmp("fmt_run.pdf")).status == 0);
    CHECK_THAT(slurp(tmp("fmt_run.pdf")), Catch::StartsWith("%PDF"));
    CHECK(script("plot_series.py", sweep() + " --run 000003 --format svg -o " + tmp("fmt_series.svg")).status == 0);
    CHECK(script("plot_trace.py", sweep() + " --run 000003 --size one-column -o " + tmp("fmt_trace.png")).status == 0);
}

TEST_CASE("a continuation's figure is titled by its ramp with units in the legend", "[scripts]") {
    const std::string t = tmp("fmt_cont.tsv"), svg = tmp("fmt_cont.svg");
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " continuation --cars 1 --a 1 --parameter slope --from 0 --to 0.02 "
                  "--step 0.01 --warmup 4 --settle 2 --window 1 --record 0 --vary k=0.5,2 -o " + t).status == 0);
    CHECK_THAT(slurp(t), Catch::Contains("\n# units: k N, slope 1, time s, mean_abs_omega rad/s, v_slope m/s, speed m/s\n"));
    const Result r = script("plot_continuation.py", t + " -o " + svg);
    INFO(r.text());
    REQUIRE(r.status == 0);
    const std::string picture = slurp(svg);
    CHECK_THAT(picture, Catch::Contains("1 cars, a = 1: slope from 0 to 0.02 in steps of 0.01, 2 s each, and back"));
    CHECK_THAT(picture, Catch::Contains("k = 0.5 N, out"));
    CHECK_THAT(picture, Catch::Contains("velocity up the slope [m/s]"));
}

TEST_CASE("an ensemble's diagram draws the majority with its share, or the shares as bands", "[scripts]") {
    const std::string cfg = tmp("fmt_ens.toml"), h5 = tmp("fmt_ens.h5");
    std::ofstream(cfg) << "name = \"ens\"\n[fixed]\ncars = 1\nduration = 2\ntransient = 1\n[vary]\n"
                          "a = [1, 1.5]\nk = [0.2, 2]\nseed = [0, 1, 2]\n";
    std::remove(h5.c_str());
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + h5 + " -q").status == 0);
    Result r = script("plot_phase_diagram.py", h5 + " --format svg -o " + tmp("fmt_ens.svg"));
    INFO(r.text());
    REQUIRE(r.status == 0);
    std::string picture = slurp(tmp("fmt_ens.svg"));
    CHECK_THAT(picture, Catch::Contains("majority label"));
    CHECK_THAT(picture, Catch::Contains("3 runs per cell (seeds)"));
    CHECK_THAT(picture, Catch::Contains("k [N]"));  // seed is no axis: k and a are
    r = script("plot_phase_diagram.py", h5 + " --ensemble --format svg -o " + tmp("fmt_ens2.svg"));
    REQUIRE(r.status == 0);
    CHECK_THAT(slurp(tmp("fmt_ens2.svg")), Catch::Contains("label shares"));
    r = script("plot_phase_diagram.py", sweep() + " --ensemble -o " + tmp("fmt_ens3.png"));
    CHECK(r.status == 2);
    CHECK_THAT(r.text(), Catch::Contains("--ensemble: every cell"));
}

TEST_CASE("wheel curves writes the (a, k) curves as JSON and CSV and plot_wheel draws the plane", "[scripts]") {
    const std::string csv = tmp("wheel_curves.csv");
    Result r = shell(std::string(SNAKESWEEP_BIN) + " wheel curves --a 1.3:1.7 --da 0.1 --json -o " + csv);
    INFO(r.text());
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("{\"name\": \"HE\", \"points\": [[1.7, "));
    CHECK_THAT(r.out, Catch::Contains("\"regions\": [{\"phase\": \"rest\", \"sample\": [1.5, "));
    CHECK_THAT(r.out, Catch::Contains("[1.6, "));  // a on its grid, no rounding residue
    CHECK_THAT(slurp(csv), Catch::Contains("\nkind,name,a,k,note\ncurve,HB,1.3,"));
    r = script("plot_wheel.py", "curves " + csv + " -o " + tmp("wheel_curves.png"));
    REQUIRE(r.status == 0);
    CHECK(colours(r) > 30);
    CHECK(shell(std::string(SNAKESWEEP_BIN) + " wheel curves --a 2:1").status == 2);
    CHECK(script("plot_wheel.py", "curves " + tmp("wheel_portrait_missing.csv") + " -o " + tmp("x.png")).status == 2);
}

TEST_CASE("no figure script cuts a text or lays a legend over its data, on screen and in one column", "[scripts]") {
    // plot_common.layout_problems from matplotlib's extents; SNAKESWEEP_FIGURE_CHECK=1 makes a
    // problem exit status 3. First the check itself: a title too long and a legend on the data.
    const std::string probe =
        "import sys; sys.path.insert(0, '" SNAKESWEEP_SOURCE_DIR "/scripts'); import plot_common as c; "
        "import matplotlib.pyplot as plt; fig, ax = plt.subplots(figsize=(3, 2)); "
        "ax.plot(range(50), range(50), label='data'); ax.legend(loc='center'); ax.set_title('x' * 200); "
        "fig.canvas.draw(); print(len(c.layout_problems(fig)))";
    const auto self = shell("/usr/bin/python3 -c \"" + probe + "\"");
    INFO(self.text());
    CHECK(self.out == "2\n");
    // a legend under the axes but over their x label and tick labels
    const std::string under =
        "import sys; sys.path.insert(0, '" SNAKESWEEP_SOURCE_DIR "/scripts'); import plot_common as c; "
        "import matplotlib.pyplot as plt; fig, ax = plt.subplots(figsize=(3, 3)); ax.plot(range(5), label='data'); "
        "ax.set_xlabel('the x label'); ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.02)); "
        "fig.tight_layout(); fig.canvas.draw(); print(c.layout_problems(fig))";
    const auto covered = shell("/usr/bin/python3 -c \"" + under + "\"");
    INFO(covered.text());
    CHECK_THAT(covered.out, Catch::Contains("the legend covers the text"));
    const std::string src = SNAKESWEEP_SOURCE_DIR;
    const std::vector<std::pair<std::string, std::string>> figures = {
        {"plot_phase_diagram.py", sweep()},
        {"plot_phase_diagram.py", sweep() + " --x k --y a --contour mean_speed"},
        {"plot_phase_diagram.py", sweep() + " --x k --y a --value mean_abs_omega --contour mean_speed"},
        {"plot_run.py", sweep() + " --run 000003 --last 3"},
        {"plot_series.py", sweep() + " --run 000003 --run 000001"},
        {"plot_trace.py", sweep() + " --run 000003"},
        {"plot_trace.py", sweep() + " --run 000003 --snapshots on"},
        {"plot_continuation.py", src + "/docs/validation/continuation/profile_slope.tsv"},
        {"plot_kc.py", src + "/docs/validation/kc/kc_a.tsv"},
        {"plot_wheel.py", "curves " + src + "/docs/figures/wheel_curves.csv"},
        {"plot_wheel.py", "diagram " + tmp("layout_diagram.csv")},
        {"plot_wheel.py", "portrait " + tmp("layout_portrait.csv")}};
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " wheel bifurcations --a 1.5 --force -o " + tmp("layout_diagram.csv")).status == 0);
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " wheel portrait --a 0.95 --k 15 --force -o " + tmp("layout_portrait.csv")).status == 0);
    // every figure at both sizes in one batch; the two figure scripts whose -o is not the
    // picture too: the fidelity figure (the committed tables) and the climb figure (its table
    // to -o, the picture to --figure)
    const std::string env = "SNAKESWEEP_FIGURE_CHECK=1 BUILD_DIR=" SNAKESWEEP_BINARY_DIR;
    std::vector<Invocation> runs;
    std::vector<std::string> what;
    for (const char* size : {"screen", "one-column"}) {
        runs.push_back({src + "/scripts/fidelity/plot_fidelity.py", env,
                        std::string("--size ") + size + " -o " + tmp("layout_fidelity.png")});
        what.push_back(std::string("plot_fidelity at ") + size);
        runs.push_back({src + "/scripts/kc_climb.py", env,
                        src + "/docs/validation/kc/climb_up.tsv " + src + "/docs/validation/kc/climb_down.tsv -o " +
                            tmp("layout_climb.tsv") + " --figure " + tmp("layout_climb.png") + " --size " + size});
        what.push_back(std::string("kc_climb at ") + size);
    }
    for (const auto& [name, args] : figures)
        for (const char* size : {"screen", "one-column"}) {
            runs.push_back({src + "/scripts/" + name, env,
                            args + " --size " + size + " -o " + tmp("layout_" + name + "_" + size + ".png")});
            what.push_back(name + " at " + size);
        }
    const std::vector<Result> results = scripts_batch(runs, "layout");
    for (std::size_t i = 0; i < runs.size(); ++i) {
        INFO(what[i] << ": " << results[i].text());
        CHECK(results[i].status == 0);
        CHECK_THAT(results[i].text(), !Catch::Contains("layout:"));
    }
}
