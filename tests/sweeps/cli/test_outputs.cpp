// Every writing command through the one output helper (output/output_file.hpp): an output that
// is an input is refused with status 2 and the input left as it was; side files are never
// followed through symlinks; a report never deletes what it did not make; a write error (a
// full disk, a full standard output) is status 1 with the reason and leaves no file behind; a
// closed pipe ends quietly.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {
using snake_test::exists;
using snake_test::slurp;
using snake_test::tmp;
namespace fs = std::filesystem;

using Result = snake_test::CommandResult;
Result shell(const std::string& cmd) { return snake_test::run_command(cmd, "outputs"); }
Result snakesweep(const std::string& args) { return shell(std::string(SNAKESWEEP_BIN) + " " + args); }
// Under a 1-block file-size limit (writes fail with EFBIG, as on a full disk); SIGXFSZ ignored.
Result snakesweep_small_disk(const std::string& args) {
    return shell("bash -c \"trap '' XFSZ; ulimit -f 1; exec " + std::string(SNAKESWEEP_BIN) + " " + args + "\"");
}

std::string fresh_dir(const std::string& name) {
    const std::string d = tmp(name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// A small finished sweep, made once; each test copies it.
const std::string& sweep() {
    static const std::string out = [] {
        const std::string cfg = tmp("outputs.toml"), h5 = tmp("outputs.h5");
        std::ofstream(cfg) << "name = \"outputs\"\n[fixed]\ncars = 2\nduration = 2\ntransient = 1\nrecord_rate = 20\n"
                              "[vary]\nk = [0.5, 2]\n";
        std::remove(h5.c_str());
        REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q").status == 0);
        return h5;
    }();
    return out;
}

std::string copy_of_sweep(const std::string& dir, const std::string& name = "b.h5") {
    const std::string p = dir + "/" + name;
    fs::copy_file(sweep(), p, fs::copy_options::overwrite_existing);
    return p;
}

// A CSV series long enough to classify (2000 samples of a sine), in `dir`.
std::string sine_csv(const std::string& dir) {
    const std::string p = dir + "/sine.csv";
    std::ofstream o(p);
    o << "t,x\n";
    for (int i = 0; i < 2000; ++i) o << i * 0.01 << "," << std::sin(0.37 * i) << "\n";
    return p;
}

// No hidden temporaries left in `dir`.
bool no_temporaries(const std::string& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string()[0] == '.') return false;
    return true;
}

void refused_and_kept(const Result& r, const std::string& input, const std::string& before) {
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("error"));
    CHECK(slurp(input) == before);
}

}  // namespace

TEST_CASE("export refuses an output that is its input, by name and through a symlink", "[outputs]") {
    const std::string d = fresh_dir("out_export"), b = copy_of_sweep(d), before = slurp(b);
    fs::create_symlink(b, d + "/link.h5");
    for (const std::string& o : {b, d + "/link.h5"})
        for (const char* fmt : {"--csv", "--json"}) {
            INFO(o << " " << fmt);
            const Result r = snakesweep("export " + b + " " + fmt + " -o " + o);
            refused_and_kept(r, b, before);
            CHECK_THAT(r.err, Catch::Contains("is the input"));
        }
    CHECK(no_temporaries(d));
}

TEST_CASE("series --curve refuses to write over the series it reads", "[outputs]") {
    const std::string d = fresh_dir("out_series"), csv = d + "/good.csv";
    {
        std::ofstream o(csv);
        o << "t,x\n";
        for (int i = 0; i < 2000; ++i) o << i * 0.01 << "," << std::sin(0.37 * i) << "\n";
    }
    const std::string before = slurp(csv);
    refused_and_kept(snakesweep("series " + csv + " --curve " + csv), csv, before);
    const std::string b = copy_of_sweep(d), hb = slurp(b);
    refused_and_kept(snakesweep("series " + b + ":/runs/000000/omega --curve " + b), b, hb);
    const Result ok = snakesweep("series " + csv + " --curve " + d + "/curve.csv");
    CHECK(ok.status == 0);
    CHECK_THAT(slurp(d + "/curve.csv"), Catch::StartsWith("# divergence curves"));
}

TEST_CASE("run, merge and simulate refuse an input, a device and a directory as output", "[outputs]") {
    const std::string d = fresh_dir("out_h5"), b = copy_of_sweep(d), before = slurp(b);
    const std::string cfg = tmp("outputs.toml"), cfg_before = slurp(cfg);
    refused_and_kept(snakesweep("merge " + b + " -o " + b), b, before);
    refused_and_kept(snakesweep("run " + cfg + " -o " + cfg + " --force"), cfg, cfg_before);
    const Result dev = snakesweep("run " + cfg + " -o /dev/null --force");
    CHECK(dev.status == 2);
    CHECK_THAT(dev.err, Catch::Contains("not a regular file"));
    CHECK(!exists("/dev/null-journal"));
    CHECK(!exists("/dev/null.lock"));
    CHECK(snakesweep("simulate --cars 1 --duration 1 -o /dev/null --force").status == 2);
    CHECK(snakesweep("simulate --cars 1 --duration 1 -o " + d).status == 2);
    CHECK(snakesweep("continuation --cars 1 --parameter k --from 1 --to 1.2 --step 0.1 -o /dev/null").status == 2);
    CHECK(snakesweep("kc --cars 1 --a 1 -o /dev/null").status == 2);
    CHECK(snakesweep("wheel bifurcations --a 1.5 -o /dev/null").status == 2);
    CHECK(snakesweep("wheel portrait --a 1.5 --k 2 -o " + d + "/").status == 2);
    CHECK(no_temporaries(d));
}

TEST_CASE("side files are never followed through symlinks", "[outputs]") {
    const std::string d = fresh_dir("out_side"), victim = d + "/victim.txt";
    std::ofstream(victim) << "the user's file\n";
    sweep();  // writes the config
    const std::string cfg = tmp("outputs.toml");
    SECTION("the lock of run") {
        fs::create_symlink(victim, d + "/sl.h5.lock");
        const Result r = snakesweep("run " + cfg + " -o " + d + "/sl.h5");
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("symlink"));
    }
    SECTION("the journal of run") {
        fs::create_symlink(victim, d + "/sj.h5-journal");
        CHECK(snakesweep("run " + cfg + " -o " + d + "/sj.h5 -q").status == 0);
        CHECK(snakesweep("info " + d + "/sj.h5").status == 0);
    }
    SECTION("a guessable temporary of simulate") {
        fs::create_symlink(victim, d + "/sp.h5.partial");
        CHECK(snakesweep("simulate --cars 1 --duration 1 -o " + d + "/sp.h5").status == 0);
        CHECK(fs::is_regular_file(fs::symlink_status(d + "/sp.h5")));
        CHECK(snakesweep("info " + d + "/sp.h5").status == 0);
    }
    CHECK(slurp(victim) == "the user's file\n");
}

TEST_CASE("report never deletes what it did not make and never replaces a directory holding its input", "[outputs]") {
    const std::string d = fresh_dir("out_report"), b = copy_of_sweep(d);
    // a user's rep2.partial/ beside the output is not looked at
    fs::create_directories(d + "/rep2.partial");
    std::ofstream(d + "/rep2.partial/notes.txt") << "mine";
    REQUIRE(snakesweep("report " + b + " -o " + d + "/rep2").status == 0);
    CHECK(slurp(d + "/rep2.partial/notes.txt") == "mine");
    // an input inside the report directory: refused, the input kept
    fs::copy_file(b, d + "/rep2/mydata.h5");
    const std::string before = slurp(d + "/rep2/mydata.h5");
    refused_and_kept(snakesweep("report " + d + "/rep2/mydata.h5 -o " + d + "/rep2"), d + "/rep2/mydata.h5", before);
    // the working directory (a report directory) as output: refused, the old report kept
    const Result here = shell("cd " + d + "/rep2 && " + std::string(SNAKESWEEP_BIN) + " report ../b.h5 -o .");
    CHECK(here.status == 2);
    CHECK_THAT(here.err, Catch::Contains("working directory"));
    CHECK(exists(d + "/rep2/index.html"));
    const Result empty = snakesweep("report " + b + " -o \"\"");
    CHECK(empty.status == 2);
    CHECK(no_temporaries(d));
}

TEST_CASE("a write error is status 1 with the reason and leaves no output behind", "[outputs]") {
    const std::string d = fresh_dir("out_full"), b = copy_of_sweep(d);
    for (const std::string& args :
         {"export " + b + " --csv -o " + d + "/s.csv", "export " + b + " --json -o " + d + "/s.json",
          "wheel portrait --a 1.5 --k 2 -o " + d + "/p.csv", "report " + b + " -o " + d + "/rep",
          "series " + sine_csv(d) + " --curve " + d + "/curve.csv"}) {
        INFO(args);
        const Result r = snakesweep_small_disk(args);
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("large"));  // "File too large": the reason, not a bare "I/O error"
    }
    CHECK(!exists(d + "/s.csv"));
    CHECK(!exists(d + "/s.json"));
    CHECK(!exists(d + "/p.csv"));
    CHECK(!exists(d + "/rep"));
    CHECK(!exists(d + "/curve.csv"));
    CHECK(no_temporaries(d));
}

TEST_CASE("a full standard output is status 1 and a closed pipe ends quietly", "[outputs]") {
    const std::string d = fresh_dir("out_stdout"), b = copy_of_sweep(d);
    for (const std::string& args : {"info " + b, "export " + b + " --csv", "export " + b + " --json",
                                    std::string("keys"), "series " + sine_csv(d),
                                    std::string("wheel fixpoints --a 1.5 --k 2")}) {
        INFO(args);
        const Result r = shell("{ " + std::string(SNAKESWEEP_BIN) + " " + args + " > /dev/full; }");
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("writing standard output: No space left on device"));
    }
    // A reader that stops early (head) closes the pipe while the program still writes: more
    // than a pipe holds (64 kB), the config text of a file made from a long commented config.
    const std::string cfg = d + "/long.toml", h5 = d + "/long.h5";
    {
        std::ofstream o(cfg);
        for (int i = 0; i < 4000; ++i) o << "# a long comment line to make the config text big, line " << i << "\n";
        o << "name = \"long\"\n[fixed]\ncars = 1\nduration = 1\ntransient = 0.5\n";
    }
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q").status == 0);
    const Result pipe = shell("{ " + std::string(SNAKESWEEP_BIN) + " info " + h5 + " --config | head -c 1 > /dev/null; }");
    CHECK(pipe.err.empty());
}

TEST_CASE("'-' is standard output for export and refused, with one message, everywhere else", "[outputs]") {
    const Result to_stdout = snakesweep("export " + sweep() + " -o -");
    INFO(to_stdout.err);
    REQUIRE(to_stdout.status == 0);
    CHECK(to_stdout.out == snakesweep("export " + sweep()).out);
    CHECK_FALSE(fs::exists("-"));
    const std::vector<std::string> refused = {"simulate --duration 1 -o -", "merge " + sweep() + " -o -", "kc --cars 1 -o -",
                                              "wheel portrait --a 1.5 --k 2 -o -", "report " + sweep() + " -o -"};
    for (const std::string& args : refused) {
        const Result r = snakesweep(args);
        INFO(args << ": " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("'-' (standard output) is no output this command writes to"));
    }
}

TEST_CASE("one rule for every output: an existing file needs --force, two outputs are never one file", "[outputs]") {
    const std::string d = fresh_dir("out_force"), b = copy_of_sweep(d);
    {
        std::ofstream o(d + "/good.csv");
        o << "t,x\n";
        for (int i = 0; i < 2000; ++i) o << i * 0.01 << "," << std::sin(0.37 * i) << "\n";
    }
    const std::string target = d + "/mine.txt";
    // each command with an -o (or --curve): refused over a user's file without --force, the file kept
    const std::vector<std::string> commands = {
        "kc --cars 1 --k-lo 0.1 --k-hi 0.2 --trial 1 --settle 0.5 --window 0.5 --tol 0.05 -o " + target,
        "wheel bifurcations --a 1.5 --k-max 3 -o " + target,
        "wheel portrait --a 0.95 --k 15 -o " + target,
        "wheel curves --a 1:1.1 -o " + target,
        "export " + b + " --csv -o " + target,
        "series " + d + "/good.csv --curve " + target,
        "continuation --cars 1 --parameter k --from 1 --to 1.2 --step 0.1 --warmup 0.5 --settle 0.2 --window 0.2 -o " + target,
    };
    for (const std::string& c : commands) {
        std::ofstream(target) << "a user's file\n";
        const Result r = snakesweep(c);
        INFO(c << ": " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("exists (use --force to overwrite)"));
        CHECK(slurp(target) == "a user's file\n");
    }
    CHECK(no_temporaries(d));
    // with --force it is replaced (the cheapest two of them)
    std::ofstream(target) << "a user's file\n";
    CHECK(snakesweep("export " + b + " --csv --force -o " + target).status == 0);
    CHECK(slurp(target) != "a user's file\n");
    std::ofstream(target) << "a user's file\n";
    CHECK(snakesweep("series " + d + "/good.csv --force --curve " + target).status == 0);
    CHECK_THAT(slurp(target), Catch::StartsWith("# divergence curves"));
    // two outputs of one command at one file, existing or not, even with --force
    for (bool existing : {false, true}) {
        const std::string both = d + "/both.h5";
        fs::remove(both);
        if (existing) std::ofstream(both) << "x";
        const Result r = snakesweep("continuation --cars 1 --parameter k --from 1 --to 1.2 --step 0.1 --warmup 0.5 --settle 0.2 "
                                    "--window 0.2 --record 0.2 --force -o " + both + " --record-h5 " + both);
        INFO(r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("two outputs are never one file"));
        CHECK(exists(both) == existing);
    }
}
