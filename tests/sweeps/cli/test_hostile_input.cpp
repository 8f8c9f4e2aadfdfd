// Input made to exhaust or confuse the program, through the command line: a dotted key deep
// enough to overflow the TOML library, a run too long to record, a huge CSV cell, non-finite
// run data, control characters and bytes that are not UTF-8 in names. Each is a clear error
// (status 2, a short message) or is made harmless; none is a signal.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {
using snake_test::slurp;
using snake_test::tmp;
namespace fs = std::filesystem;

using Result = snake_test::CommandResult;
Result shell(const std::string& cmd) { return snake_test::run_command(cmd, "hostile"); }
Result snakesweep(const std::string& args) { return shell(std::string(SNAKESWEEP_BIN) + " " + args); }

std::string small_config(const std::string& path, const std::string& name = "hostile") {
    std::ofstream(path) << "name = \"" << name << "\"\n[fixed]\ncars = 1\nduration = 1\ntransient = 0.5\n";
    return path;
}

// Valid JSON text (python's json module is strict about UTF-8 when reading bytes).
bool valid_json(const std::string& path) {
    return shell("/usr/bin/python3 -c \"import json,sys; json.loads(open(sys.argv[1],'rb').read().decode('utf-8'))\" " +
                 path)
               .status == 0;
}
}  // namespace

TEST_CASE("a dotted key 50,000 parts deep is refused before the TOML library sees it", "[hostile]") {
    const std::string cfg = tmp("deep.toml");
    {
        std::ofstream o(cfg);
        o << "name = \"deep\"\n";
        for (int i = 0; i < 50000; ++i) o << (i ? ".a" : "a");
        o << " = 1\n";
    }
    const Result r = snakesweep("run " + cfg + " --dry-run");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(cfg + ":2") && Catch::Contains("more than 64 parts"));
}

TEST_CASE("a run too long to record in memory is refused with the figure", "[hostile]") {
    const Result r = snakesweep("simulate --cars 1 --duration 1e7 -o " + tmp("long.h5"));
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("GB") && Catch::Contains("more than this machine's limit"));
    const std::string cfg = tmp("long.toml");
    std::ofstream(cfg) << "name = \"long\"\n[fixed]\ncars = 1\nduration = 1e7\ntransient = 1\n";
    const Result s = snakesweep("run " + cfg + " --dry-run");
    CHECK(s.status == 2);
    CHECK_THAT(s.err, Catch::Contains("duration") && Catch::Contains("GB"));
}

TEST_CASE("a huge CSV cell is quoted in at most 80 characters and a huge line refused", "[hostile]") {
    const std::string csv = tmp("cell.csv");
    {
        std::ofstream o(csv);
        o << "t,x\n0,1\n0.1," << std::string(500000, 'y') << "\n";
    }
    const Result r = snakesweep("series " + csv);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("... (500000 bytes)"));
    CHECK(r.err.size() < 400);
    const std::string line = tmp("line.csv");
    {
        std::ofstream o(line);
        o << "t,x\n0," << std::string(3 << 20, '1') << "\n";
    }
    const Result l = snakesweep("series " + line);
    CHECK(l.status == 2);
    CHECK_THAT(l.err, Catch::Contains(line + ":2: a line of more than 1 MiB"));
    CHECK(l.err.size() < 400);
}

TEST_CASE("classify never labels a run from data that is not finite", "[hostile]") {
    const std::string cfg = small_config(tmp("nan.toml")), h5 = tmp("nan.h5");
    std::remove(h5.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q --no-classify").status == 0);
    REQUIRE(shell("/usr/bin/python3 -c \"import h5py,numpy as np; f=h5py.File('" + h5 +
                  "','r+'); d=f['runs/000000/omega']; d[...]=np.nan\"")
                .status == 0);
    const Result r = snakesweep("classify " + h5);
    CHECK(r.status == 0);
    // the dataset, the first bad sample, its time and column
    CHECK_THAT(r.err, Catch::Contains(h5 + ": /runs/000000/omega: sample 0 of ") &&
                          Catch::Contains(" (t = 0 s), column 0, is NaN; labelled error"));
    const Result e = snakesweep("export " + h5 + " --json");
    CHECK_THAT(e.out, Catch::Contains("\"label\": \"error\""));
    CHECK_THAT(e.out, !Catch::Contains("\"label\": \"chaotic\""));
}

TEST_CASE("info prints no control characters from a file and JSON output is always UTF-8", "[hostile]") {
    const std::string d = tmp("names");
    fs::remove_all(d);
    fs::create_directories(d);
    // a config name that would set the terminal's title and ring its bell
    const std::string cfg = d + "/esc.toml", h5 = d + "/esc.h5";
    small_config(cfg, "\\u001b]0;owned\\u0007bell");
    REQUIRE(snakesweep("run " + cfg + " -o " + h5 + " -q").status == 0);
    const Result r = snakesweep("info " + h5 + " --config");
    CHECK(r.status == 0);
    CHECK(r.out.find('\x1b') == std::string::npos);
    CHECK(r.out.find('\x07') == std::string::npos);
    CHECK_THAT(r.out, Catch::Contains("\\x1b]0;owned\\x07bell"));
    std::ofstream(d + "/info.json") << snakesweep("info " + h5 + " --json").out;
    CHECK(valid_json(d + "/info.json"));
    // a CSV header that is not UTF-8 (Latin-1 "Temp\xe9rature")
    const std::string csv = d + "/latin1.csv";
    {
        std::ofstream o(csv, std::ios::binary);
        o << "t,Temp\xe9rature\n";
        for (int i = 0; i < 3000; ++i) o << i * 0.01 << "," << std::sin(0.21 * i) << "\n";
    }
    const Result s = snakesweep("series " + csv + " --json");
    CHECK(s.status == 0);
    std::ofstream(d + "/series.json") << s.out;
    CHECK(valid_json(d + "/series.json"));
    CHECK_THAT(s.out, Catch::Contains("Temp\\ufffdrature"));
    const Result text = snakesweep("series " + csv);
    CHECK_THAT(text.out, Catch::Contains("Temp\\xe9rature"));
}

TEST_CASE("a run that runs out of memory is recorded as an error and the sweep exits 1", "[hostile]") {
    if (std::getenv("ASAN_OPTIONS")) {  // AddressSanitizer reserves terabytes of address space
        WARN("skipped under the sanitizers: an address-space limit cannot be set");
        return;
    }
    // 600 s at 1 kHz: 6e5 samples x 22 columns, about 320 MB while written; the process may
    // have 150 MB of address space (it starts in about 60 MB).
    const std::string cfg = tmp("oom.toml"), h5 = tmp("oom.h5");
    std::ofstream(cfg) << "name = \"oom\"\n[fixed]\ncars = 1\ndt = 0.001\nduration = 600\ntransient = 1\nrecord_rate = 1000\n";
    std::remove(h5.c_str());
    const Result r = shell("bash -c 'ulimit -v 150000; exec " + std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + h5 +
                           " -q --threads 1'");
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("1 run(s) ran out of memory"));
    const Result info = snakesweep("info " + h5);
    CHECK_THAT(info.out, Catch::Contains("status    error 1"));
}

TEST_CASE("a file that crashes the HDF5 library itself is refused as damaged, not a crash", "[hostile]") {
    // Found by scripts/fuzz.sh (fuzz_h5): a global heap object whose length runs past its
    // collection; HDF5 1.10.8's H5HG_read copies past the buffer when the root's
    // variable-length string attributes are read (docs/validation/fuzzing.md). The probe reads it in a
    // child process (output/h5_probe.hpp).
    const std::string bad = std::string(SNAKESWEEP_SOURCE_DIR) + "/tests/data/hdf5_global_heap_crash.h5";
    for (const std::string& args : {"info " + bad, "export " + bad, "classify --dry-run " + bad,
                                    "report " + bad + " -o " + tmp("crash_report"), "merge " + bad + " -o " + tmp("m.h5")}) {
        INFO(args);
        const Result r = snakesweep(args);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("the HDF5 library") && Catch::Contains("the file is damaged"));
    }
}

TEST_CASE("a FIFO, a device or a directory given as an input file is refused, not read", "[hostile]") {
    // series of a FIFO blocked until someone wrote to it; info called /dev/null an empty sweep
    const std::string fifo = tmp("input.fifo");
    std::remove(fifo.c_str());
    REQUIRE(shell("mkfifo " + fifo).status == 0);
    const struct {
        std::string args, says;
    } cases[] = {
        {"series " + fifo, fifo + " is a FIFO (a named pipe), not a file"},
        {"info " + fifo, fifo + " is a FIFO (a named pipe), not a file"},
        {"classify " + fifo, fifo + " is a FIFO (a named pipe), not a file"},
        {"report " + fifo + " -o " + tmp("fifo_report"), fifo + " is a FIFO (a named pipe), not a file"},
        {"info /dev/null", "/dev/null is a character device, not a file"},
        {"series /dev/zero", "/dev/zero is a character device, not a file"},
        {"series " + tmp(""), " is a directory, not a file"},
    };
    for (const auto& c : cases) {
        const Result r = shell("timeout 20 " + std::string(SNAKESWEEP_BIN) + " " + c.args);
        INFO(c.args << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.says));
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("a file-size limit ends a sweep with one line, no HDF5 stack and no SIGXFSZ", "[hostile]") {
    // the writer thread printed HDF5's whole diagnostic stack of a full disk (the library
    // keeps its error settings per thread), and ulimit -f killed the process with SIGXFSZ
    const std::string cfg = tmp("fsize.toml"), h5 = tmp("fsize.h5");
    std::ofstream(cfg) << "[fixed]\ncars = 2\nduration = 2\ntransient = 1\n[vary]\nk = [0.5, 1, 1.5, 2]\n";
    std::remove(h5.c_str());
    const Result r = shell("bash -c \"ulimit -f 20; exec " + std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + h5 +
                           " -q\"");
    INFO(r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("File too large") && Catch::Contains("--resume completes"));
    CHECK_THAT(r.err, !Catch::Contains("HDF5-DIAG") && !Catch::Contains("#000"));
    // the file keeps its last commit, which --resume completes without the limit
    const Result done = snakesweep("run " + cfg + " -o " + h5 + " --resume -q");
    INFO(done.err);
    CHECK(done.status == 0);
}

TEST_CASE("options that cannot be served are refused at once", "[hostile]") {
    const struct {
        std::string args, says;
    } cases[] = {
        // --k-max 1e308 overflowed the search of wheel curves, which never ended
        {"wheel curves --k-max 1e308", "--k-max: Value 1e308 not in range"},
        {"wheel bifurcations --k-max 1e308", "--k-max: Value 1e308 not in range"},
        {"wheel bifurcations --k-start 1e300", "--k-start: Value 1e300 not in range"},
        {"wheel curves --tau 1e300", "--tau: Value 1e300 not in range"},
        // two formats asked for: one was silently dropped
        {"export " + tmp("any.h5") + " --csv --json", "--csv excludes --json"},
    };
    for (const auto& c : cases) {
        const Result r = shell("timeout 20 " + std::string(SNAKESWEEP_BIN) + " " + c.args);
        INFO(c.args << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.says));
    }
}
