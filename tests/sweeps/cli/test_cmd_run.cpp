// `snakesweep run` and `snakesweep export` end to end.
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

namespace {
using snake_test::tmp;
using snake_test::exists;
std::string write(const std::string& name, const std::string& text) {
    std::ofstream(tmp(name)) << text;
    return tmp(name);
}
using snake_test::slurp;
using Result = snake_test::CommandResult;
Result run(const std::string& args) { return snake_test::run_snakesweep(args, "run"); }
const char* kTiny = "[fixed]\ncars = 1\nduration = 1\ntransient = 0.5\n[vary]\nk = [1, 2]\n";
}  // namespace

TEST_CASE("run writes the sweep and export writes its summary as CSV", "[cli]") {
    const std::string cfg = write("tiny.toml", kTiny), out = tmp("tiny.h5"), csv = tmp("tiny.csv");
    std::remove(out.c_str());
    const auto r = run("run " + cfg + " -o " + out + " --threads 2");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("warning"));  // the short window
    CHECK_THAT(r.err, Catch::Contains("2/2 runs"));
    {
        const auto f = snake::out::H5File::open(out, false);
        CHECK(f.read_summary().size() == 2);
        CHECK(f.run_ids() == std::vector<std::string>{"000000", "000001"});
        // labelled by default: a single car with k = 1 and 2 moves straight
        const auto cols = f.summary_columns();
        const auto label = std::find_if(cols.begin(), cols.end(), [](const auto& c) { return c.name == "label"; });
        REQUIRE(label != cols.end());
        for (const auto& row : f.read_summary()) CHECK(std::get<std::string>(row[static_cast<std::size_t>(label - cols.begin())]) != "");
        // every column says what it holds, and every number column its units ("1": dimensionless)
        for (const auto& c : cols) {
            INFO("column " << c.name);
            CHECK_FALSE(c.description.empty());
            if (c.type != snake::out::Column::Type::str) CHECK_FALSE(c.units.empty());
        }
        const auto units_of = [&](const char* name) {
            return std::find_if(cols.begin(), cols.end(), [&](const auto& c) { return c.name == name; })->units;
        };
        CHECK(units_of("a") == "1");
        CHECK(units_of("k") == "N");
        CHECK(units_of("lr_sync") == "1");
        CHECK(units_of("swing_freq") == "Hz");
    }
    REQUIRE(run("export " + out + " --csv -o " + csv).status == 0);
    const std::string text = slurp(csv);
    CHECK(text.rfind("run_id,cars,k,a,", 0) == 0);
    CHECK(std::count(text.begin(), text.end(), '\n') == 3);
    REQUIRE(run("export " + out + " --json -o " + tmp("tiny.json")).status == 0);
    const std::string json = slurp(tmp("tiny.json"));
    CHECK(json.rfind("[", 0) == 0);
    CHECK_THAT(json, Catch::Contains("{\"run_id\": 0, \"cars\": 1, \"k\": 1,"));
    CHECK_THAT(json, Catch::Contains("\"status\": \"ok\""));
    // exists: refused without --force
    CHECK(run("run " + cfg + " -o " + out).status == 2);
    const auto forced = run("run " + cfg + " -o " + out + " --force -q");
    INFO(forced.err);
    CHECK(forced.status == 0);
}

TEST_CASE("run --resume of a complete file leaves it byte for byte as it was and labels an unlabelled one", "[cli]") {
    const std::string cfg = write("tiny_resume.toml", kTiny), out = tmp("tiny_resume.h5"), bare = tmp("tiny_resume_bare.h5");
    std::remove(out.c_str());
    std::remove(bare.c_str());
    REQUIRE(run("run " + cfg + " -o " + out + " -q").status == 0);
    const std::string before = slurp(out);
    const auto again = run("run " + cfg + " -o " + out + " --resume");
    INFO(again.err);
    CHECK(again.status == 0);
    CHECK_THAT(again.err, Catch::Contains("nothing to do: " + out + " is complete (2 runs, labelled); it was left as it was"));
    CHECK_THAT(again.err, !Catch::Contains("progress"));
    CHECK(slurp(out) == before);  // was rewritten (and grew) at every resume
    // a complete file without labels: the runs left alone, the labels added
    REQUIRE(run("run " + cfg + " -o " + bare + " -q --no-classify").status == 0);
    const auto labelled = run("run " + cfg + " -o " + bare + " --resume");
    INFO(labelled.err);
    CHECK(labelled.status == 0);
    CHECK_THAT(labelled.err, Catch::Contains("labelled now"));
    const auto f = snake::out::H5File::open(bare, false);
    const auto cols = f.summary_columns();
    CHECK(std::any_of(cols.begin(), cols.end(), [](const auto& c) { return c.name == "label"; }));
}

TEST_CASE("run --preset applies a preset first, the file says which, and a config that names one too is refused", "[cli]") {
    const std::string cfg = write("preset_run.toml", kTiny), out = tmp("preset_run.h5");
    std::remove(out.c_str());
    const auto r = run("run " + cfg + " -o " + out + " --preset reference -q");
    INFO(r.err);
    REQUIRE(r.status == 0);
    {
        const auto f = snake::out::H5File::open(out, false);
        CHECK(std::get<double>(f.attrs("runs/000000").at("dt")) == 0.001);
        CHECK(std::get<std::string>(f.root_attrs().at("preset")) == "reference");
    }
    CHECK_THAT(run("info " + out).out, Catch::Contains("preset    reference"));
    // --resume without the preset is another config: refused, the file untouched
    CHECK(run("run " + cfg + " -o " + out + " --resume -q").status == 2);
    CHECK(run("run " + cfg + " -o " + out + " --preset reference --resume -q").status == 0);
    // an older name stands for its preset, and the file stores the preset's own name
    std::remove(out.c_str());
    REQUIRE(run("run " + cfg + " -o " + out + " --preset faithful -q").status == 0);
    CHECK(std::get<std::string>(snake::out::H5File::open(out, false).root_attrs().at("preset")) == "reference");
    // without --preset: the defaults, named
    std::remove(out.c_str());
    REQUIRE(run("run " + cfg + " -o " + out + " -q").status == 0);
    CHECK(std::get<std::string>(snake::out::H5File::open(out, false).root_attrs().at("preset")) == "default");
    // both ways at once, or an unknown name: bad input, nothing written
    const std::string both = write("preset_both.toml", std::string("preset = \"fastest\"\n") + kTiny), none = tmp("preset_none.h5");
    std::remove(none.c_str());
    const auto twice = run("run " + both + " -o " + none + " --preset reference -q");
    CHECK(twice.status == 2);
    CHECK_THAT(twice.err, Catch::Contains("preset_both.toml:1: key 'preset'") && Catch::Contains("give one of them"));
    const auto unknown = run("run " + cfg + " -o " + none + " --preset quick -q");
    CHECK(unknown.status == 2);
    CHECK_THAT(unknown.err, Catch::Contains("unknown preset 'quick'; expected one of: default, reference, fastest"));
    CHECK_FALSE(exists(none));
}

TEST_CASE("dry-run prints the plan and the cost and writes nothing", "[cli]") {
    const std::string cfg = write("dry.toml", "[vary]\nk = {from = 0, to = 1, step = 0.1}\na = [0.5, 1]\n"), out = tmp("dry.h5");
    std::remove(out.c_str());
    const auto r = run("run " + cfg + " -o " + out + " --dry-run");
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("runs          22"));
    CHECK_THAT(r.out, Catch::Contains("core-seconds"));
    CHECK_THAT(r.out, Catch::Contains("run_id"));
    CHECK(!exists(out));
}

TEST_CASE("the run limit is checked from the axes' sizes, before any run is expanded", "[cli]") {
    // 1e12 runs: refused at once, in a process that may not take more than 1 GB of address
    // space (the grid expanded would take terabytes; the id list alone 8 TB)
    const std::string big = write("big.toml", "[fixed]\nduration = 20\ntransient = 5\n[vary]\n"
                                              "k = {from = 0, to = 20, num = 1000000}\n"
                                              "a = {from = 0.1, to = 1, num = 1000000}\n");
    const std::string out = tmp("big.h5");
    std::remove(out.c_str());
    auto bounded = [&](const std::string& args) {
        return snake_test::run_command("ulimit -v 1000000; " + std::string(SNAKESWEEP_BIN) + " " + args, "limit");
    };
    for (const char* opts : {"", " --yes", " --dry-run --yes", " --max-runs 10000000 --dry-run"}) {
        const auto r = bounded("run " + big + " -o " + out + opts);
        INFO(opts << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("big.toml:6: key 'a': the grid has 1000000000000 runs (about"));
        CHECK_THAT(r.err, Catch::Contains("core-years, estimated from 10000 of them"));
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(!exists(out));
    }
    CHECK_THAT(bounded("run " + big + " -o " + out).err, Catch::Contains("more than the 1000000 allowed; to run them: --max-runs N"));
    CHECK_THAT(bounded("run " + big + " -o " + out + " --yes").err, Catch::Contains("in shards"));
    // a shard of a million runs of it is a sweep like another: planned from a sample, not expanded
    const auto shard = bounded("run " + big + " -o " + out + " --shard 7/1000000 --dry-run");
    INFO(shard.err);
    CHECK(shard.status == 0);
    CHECK_THAT(shard.out, Catch::Contains("runs          1000000000000 (shard 7/1000000: 1000000)"));
    CHECK_THAT(shard.out, Catch::Contains("idle core") && Catch::Contains("; runs that stop early take less; from an even sample of 10000 of the runs)"));
    CHECK_THAT(shard.out, Catch::Contains("       7 "));
    CHECK_THAT(shard.out, Catch::Contains("1000007 "));
    // 2,000,000 runs: refused by default, planned with --max-runs (the estimate from a sample
    // within 1 % of the exact sum over a regular grid)
    const std::string mid = write("mid.toml", "[fixed]\nduration = 20\ntransient = 5\n[vary]\n"
                                              "k = {from = 0, to = 20, num = 1000}\ncars = [1, 2]\n"
                                              "a = {from = 0.1, to = 1, num = 1000}\n");
    CHECK(bounded("run " + mid + " -o " + out + " --dry-run").status == 2);
    const auto planned = bounded("run " + mid + " -o " + out + " --dry-run --max-runs 2000000");
    INFO(planned.err);
    REQUIRE(planned.status == 0);
    CHECK_THAT(planned.out, Catch::Contains("simulated     40000000 s in all"));
    CHECK(bounded("run " + mid + " -o " + out + " --max-runs 0").status != 0);
    CHECK(bounded("run " + mid + " -o " + out + " --max-runs 10000001").status != 0);
    CHECK(!exists(out));
}

TEST_CASE("bad configs exit with status 2 and a message and create no output file", "[cli]") {
    struct Case {
        const char* text;
        const char* says;
    };
    const Case cases[] = {
        {"[fixed]\nbogus = 1\n", "bad.toml:2: key 'fixed.bogus': unknown parameter"},
        {"[fixed]\nk = true\n", "bad.toml:2: key 'fixed.k': expected a number"},
        {"[vary]\nk = []\n", "empty list"},
        {"[vary]\nk = {from = 0, to = 1, step = -1}\n", "wrong sign"},
        {"[fixed]\ncars = 0\n", "key 'fixed.cars'"},
        {"[fixed]\nk = -1\n", "key 'fixed.k': must be >= 0"},
        {"[fixed\nk = 1\n", "bad.toml:1: TOML syntax error"},
        {"[vary]\nk = {from = 0, to = 1, num = 1001}\na = {from = 0, to = 1, num = 1001}\n",
         "bad.toml:3: key 'a': the grid has 1002001 runs (about"},
    };
    for (const Case& c : cases) {
        const std::string cfg = write("bad.toml", c.text), out = tmp("bad_out.h5");
        std::remove(out.c_str());
        const auto r = run("run " + cfg + " -o " + out);
        INFO(c.text << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.says));
        CHECK(!exists(out));
    }
    const auto missing = run("run " + tmp("no_such_config.toml") + " -o " + tmp("x.h5"));
    CHECK(missing.status == 2);
    CHECK_THAT(missing.err, Catch::Contains("cannot read the config file"));
    CHECK(run("run " + write("ok.toml", kTiny) + " -o " + tmp("x.h5") + " --shard 2/2").status == 2);
    CHECK(run("export " + tmp("no_such.h5")).status == 2);
    // a directory as the config, "-o -", and the config as its own output are refused
    const auto dir = run("run " + tmp("") + " -o " + tmp("d.h5"));
    CHECK(dir.status == 2);
    CHECK_THAT(dir.err, Catch::Contains("not a config file"));
    const std::string self = write("self.toml", kTiny);
    const auto dash = run("run " + self + " -o -");
    CHECK(dash.status == 2);
    CHECK_THAT(dash.err, Catch::Contains("standard output"));
    const auto over = run("run " + self + " -o " + self + " --force");
    CHECK(over.status == 2);
    CHECK_THAT(over.err, Catch::Contains("refusing to overwrite"));
    CHECK(snake_test::slurp(self) == kTiny);  // untouched
    const auto nan = run("simulate --k nan -o " + tmp("nan.h5"));
    CHECK(nan.status == 2);
    CHECK_THAT(nan.err, Catch::Contains("--k nan: expected a finite number"));
    CHECK(run("wheel fixpoints --a nan").status == 2);
    // --resume on a file that is not a sweep file, an output directory that does not exist
    const auto notes = run("run " + self + " -o " + self + ".txt --resume");
    CHECK(notes.status == 2);
    std::ofstream(self + ".txt") << "not hdf5\n";
    const auto text = run("run " + self + " -o " + self + ".txt --resume");
    CHECK(text.status == 2);
    CHECK_THAT(text.err, Catch::Contains("not a sweep file"));
    CHECK(run("run " + self + " -o /nonexistent/dir/x.h5").status == 2);
}

TEST_CASE("the paper-modes sweep: labels of the converged engine", "[cli][physics][slow]") {
    // docs/classify.md: 300 s runs, labels over 200-300 s.
    const std::string out = tmp("paper_modes.h5");
    const auto r = run(std::string("run ") + SNAKESWEEP_SOURCE_DIR + "/sweeps/examples/paper_modes.toml -o " + out + " --force -q");
    REQUIRE(r.status == 0);
    const auto f = snake::out::H5File::open(out, false);
    const auto cols = f.summary_columns();
    std::size_t label = 0, omega = 0;
    for (std::size_t c = 0; c < cols.size(); ++c) {
        if (cols[c].name == "label") label = c;
        if (cols[c].name == "mean_omega") omega = c;
    }
    const auto rows = f.read_summary();
    REQUIRE(rows.size() == 6);
    // (0.5, 0.5) does not start from the original's start; (1, 1) meanders (snakes) both
    // ways, head first and tail first within 10 %; (1, 5) is chaotic both ways: the paper's
    // modes, with the original's contact model (docs/validation/fidelity.md, docs/classify.md)
    CHECK(std::get<std::string>(rows[0][label]) == "stationary");
    CHECK(std::get<std::string>(rows[1][label]) == "stationary");
    CHECK(std::get<std::string>(rows[2][label]) == "meandering");
    CHECK(std::get<std::string>(rows[3][label]) == "meandering");
    CHECK(std::get<double>(rows[2][omega]) == Approx(-std::get<double>(rows[3][omega])).epsilon(0.1));
    for (std::size_t i : {4, 5}) CHECK(std::get<std::string>(rows[i][label]) == "chaotic");
}

TEST_CASE("a damaged file gives one line that says what and where and never HDF5's error stack", "[cli]") {
    const std::string cfg = write("damaged.toml", kTiny), out = tmp("damaged_src.h5"), cut = tmp("damaged.h5");
    std::remove(out.c_str());
    REQUIRE(run("run " + cfg + " -o " + out + " -q").status == 0);
    {
        std::ifstream in(out, std::ios::binary);
        std::string head(3000, '\0');
        in.read(head.data(), 3000);
        std::ofstream(cut, std::ios::binary) << head;
    }
    for (const std::string& cmd : {"export " + cut, "info " + cut, "classify " + cut, "run " + cfg + " -o " + cut + " --resume"}) {
        INFO(cmd);
        const auto r = run(cmd);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(cut) && Catch::Contains("truncated file"));
        CHECK_THAT(r.err, !Catch::Contains("HDF5-DIAG") && !Catch::Contains("#000"));
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') <= 2);  // the warning about the short window, the error
    }
}

TEST_CASE("an output in a missing directory or that is a directory or an input is refused with status 2", "[cli]") {
    const std::string cfg = write("outdir.toml", kTiny), src = tmp("outdir_src.h5");
    for (const std::string& cmd : {"run " + cfg + " -o " + tmp("no_such_dir/x.h5"), "run " + cfg + " -o " + tmp(""),
                                   "merge " + src + " -o " + tmp("no_such_dir/x.h5")}) {
        INFO(cmd);
        const auto r = run(cmd);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("does not exist") || Catch::Contains("is a directory"));
    }
    std::remove(src.c_str());
    REQUIRE(run("run " + cfg + " -o " + src + " -q").status == 0);
    const auto r = run("merge " + src + " -o " + src + " --force");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("refusing to overwrite"));
}

TEST_CASE("a sweep with [classify] model_tests stores the model evidence and the label follows it", "[cli]") {
    const std::string cfg = write("model.toml",
                                  "[fixed]\ncars = 5\nduration = 10\ntransient = 4\n[vary]\nk = [2, 5]\n"
                                  "[classify]\nmodel_tests = true\nmodel_pairs = 3\nmodel_max_horizon = 2\n");
    const std::string out = tmp("model.h5");
    std::remove(out.c_str());
    const auto r = run("run " + cfg + " -o " + out + " --threads 2");
    INFO(r.err);
    REQUIRE(r.status == 0);
    auto column = [](const snake::out::H5File& f, const std::string& name) {
        const auto cols = f.summary_columns();
        for (std::size_t c = 0; c < cols.size(); ++c)
            if (cols[c].name == name) return c;
        FAIL("no column " << name);
        return std::size_t{0};
    };
    std::string chaotic_run;  // a run the data call chaotic or meandering, whose label the model decides
    {
        const auto f = snake::out::H5File::open(out, false);
        const auto rows = f.read_summary();
        REQUIRE(rows.size() == 2);
        const std::size_t lc = column(f, "label"), ec = column(f, "chaos_evidence"), mc = column(f, "model_lyapunov");
        for (const auto& row : rows) {
            const double lambda = std::get<double>(row[mc]);
            CHECK(std::isfinite(lambda));
            const std::string label = std::get<std::string>(row[lc]), evidence = std::get<std::string>(row[ec]);
            const auto a = f.attrs("runs/" + std::string(6 - std::to_string(std::get<std::int64_t>(row[0])).size(), '0') +
                                   std::to_string(std::get<std::int64_t>(row[0])));
            CHECK(std::get<double>(a.at("model_lyapunov")) == lambda);
            if (label == "chaotic" || label == "meandering" || label == "irregular") {
                CHECK(evidence != "data");
                chaotic_run = "runs/" + std::string(6 - std::to_string(std::get<std::int64_t>(row[0])).size(), '0') +
                              std::to_string(std::get<std::int64_t>(row[0]));
            } else {
                CHECK(evidence == "data");
            }
        }
    }
    REQUIRE_FALSE(chaotic_run.empty());
    // the model's verdict decides between chaotic and meandering: flip it and label again
    for (const char* verdict : {"regular", "chaotic"}) {
        {
            auto f = snake::out::H5File::open(out, true);
            f.set_attr(chaotic_run, "model_exponent_verdict", std::string(verdict));
            f.flush();
        }
        REQUIRE(run("classify " + out).status == 0);
        const auto f = snake::out::H5File::open(out, false);
        const auto rows = f.read_summary();
        const std::size_t lc = column(f, "label");
        bool seen = false;
        for (const auto& row : rows) {
            const std::string label = std::get<std::string>(row[lc]);
            // a regular model exponent leaves chaos not shown: irregular (or meandering where the swing is regular)
            seen |= std::string(verdict) == "regular" ? label == "meandering" || label == "irregular" : label == "chaotic";
        }
        CHECK(seen);
    }
}

TEST_CASE("run of an [adaptive] config says how many of the grid's runs it took", "[cli]") {
    const std::string cfg = write("adaptive.toml",
                                  "[fixed]\ncars = 1\nduration = 4\ntransient = 2\n[vary]\na = [0.6, 1.0, 1.4]\n"
                                  "k = {from = 0.1, to = 1.3, step = 0.3}\n[adaptive]\nlevels = 1\n");
    const std::string out = tmp("adaptive_cli.h5");
    std::remove(out.c_str());
    const auto r = run("run " + cfg + " -o " + out + " --threads 2");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("adaptive: ") && Catch::Contains("of the grid's 15 runs"));
    const auto f = snake::out::H5File::open(out, false);
    const auto cols = f.summary_columns();
    CHECK(std::any_of(cols.begin(), cols.end(), [](const auto& c) { return c.name == "label"; }));  // labelled like any sweep
}
