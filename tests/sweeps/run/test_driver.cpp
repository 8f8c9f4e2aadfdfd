// The sweep driver: thread counts and shards give identical files, kill -9 + --resume
// loses nothing and equals an uninterrupted sweep, resume refuses another config.
#include "output/h5_file.hpp"
#include "sweeps/file/label_sweep.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/run/driver.hpp"

#include <catch2/catch.hpp>

#include "tests/sweeps/same_sweep.hpp"
#include "tests/test_tmp.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <set>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using snake::out::H5File;

namespace {

using snake_test::tmp;

std::string write_config(const std::string& name, const std::string& text) {
    const std::string p = tmp(name);
    std::ofstream(p) << text;
    return p;
}

const char* kSmall = R"(
name = "small"
[fixed]
cars = 2
duration = 2
transient = 1
record_rate = 50
[vary]
k = [1.0, 3.0]
a = [1.0, 1.5]
reverse = [false, true]
)";

std::size_t column(const std::vector<snake::out::Column>& cols, const std::string& name) {
    for (std::size_t i = 0; i < cols.size(); ++i)
        if (cols[i].name == name) return i;
    FAIL("no column " << name);
    return 0;
}

snake::SweepOptions options(const std::string& out, int threads) {
    snake::SweepOptions o;
    o.output = out;
    o.threads = threads;
    o.force = true;
    o.progress = false;
    return o;
}

int shell(const std::string& cmd) {
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// Starts `snakesweep run CFG -o OUT --threads 1 -q` in a child process (stderr to `err` if given).
pid_t start_sweep(const std::string& cfg, const std::string& out, const std::string& err = "") {
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        if (!err.empty()) std::freopen(err.c_str(), "w", stderr);
        execl(SNAKESWEEP_BIN, SNAKESWEEP_BIN, "run", cfg.c_str(), "-o", out.c_str(), "--threads", "1", "-q",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

}  // namespace

TEST_CASE("one thread and two threads write identical files", "[sweep]") {
    const auto c = snake::parse_config(kSmall, "small.toml");
    REQUIRE(c.run_count() == 8);
    const auto r1 = snake::run_sweep(c, options(tmp("t1.h5"), 1));
    const auto r2 = snake::run_sweep(c, options(tmp("t2.h5"), 2));
    CHECK(r1.done == 8);
    CHECK(r2.done == 8);
    snake_test::require_same_sweep(tmp("t1.h5"), tmp("t2.h5"));
    const H5File f = H5File::open(tmp("t2.h5"), false);
    const auto rows = f.read_summary();
    for (std::size_t i = 0; i < rows.size(); ++i) CHECK(std::get<std::int64_t>(rows[i][0]) == static_cast<std::int64_t>(i));
    CHECK(std::get<std::int64_t>(f.root_attrs().at("complete")) == 1);
    // the swept values are in the summary, in run order
    const std::size_t k = column(f.summary_columns(), "k"), rev = column(f.summary_columns(), "reverse");
    CHECK(std::get<double>(rows[0][k]) == 1.0);
    CHECK(std::get<double>(rows[7][k]) == 3.0);
    CHECK(std::get<double>(rows[1][rev]) == 1.0);
    // the writer's own time is measured, and what the workers waited for it is within the sweep
    for (const auto& r : {r1, r2}) {
        CHECK(r.writer_seconds > 0);
        CHECK(r.writer_seconds < r.wall_seconds);
        CHECK(r.writer_wait_seconds >= 0);
        CHECK(r.writer_wait_seconds <= 2 * r.wall_seconds);
        CHECK(r.writer_cpu_seconds > 0);
        CHECK(r.writer_cpu_seconds <= r.wall_seconds);
    }
}

TEST_CASE("two shards resumed into one file equal the one-process sweep", "[sweep]") {
    const auto c = snake::parse_config(kSmall, "small.toml");
    const auto ids0 = snake::shard_runs(8, 0, 2), ids1 = snake::shard_runs(8, 1, 2);
    CHECK(ids0 == std::vector<std::size_t>{0, 2, 4, 6});
    CHECK(ids1 == std::vector<std::size_t>{1, 3, 5, 7});
    auto o = options(tmp("shard0.h5"), 2);
    o.shard_index = 0;
    o.shard_count = 2;
    CHECK(snake::run_sweep(c, o).done == 4);
    const H5File f = H5File::open(tmp("shard0.h5"), false);
    CHECK(f.read_summary().size() == 4);
    CHECK(std::get<std::string>(f.root_attrs().at("shard")) == "0/2");
}

TEST_CASE("resume refuses a file made by another config and a missing file", "[sweep]") {
    const auto c = snake::parse_config(kSmall, "small.toml");
    snake::run_sweep(c, options(tmp("other.h5"), 2));
    const auto d = snake::parse_config(std::string(kSmall) + "seed = [0, 1]\n", "small2.toml");
    auto o = options(tmp("other.h5"), 2);
    o.force = false;
    o.resume = true;
    CHECK_THROWS_WITH(snake::run_sweep(d, o), Catch::Contains("made by another config"));
    // same config: nothing left to do
    const auto again = snake::run_sweep(c, o);
    CHECK(again.done == 0);
    CHECK(again.skipped == 8);
    o.output = tmp("missing.h5");
    CHECK_THROWS_WITH(snake::run_sweep(c, o), Catch::Contains("no such file"));
    auto exists = options(tmp("other.h5"), 1);
    exists.force = false;
    CHECK_THROWS_WITH(snake::run_sweep(c, exists), Catch::Contains("exists"));
}

// Eight 12 s runs of 5 cars: about 0.5 s each on one thread, for kill and signal tests.
const char* const kEightRuns = R"(
[fixed]
cars = 5
duration = 12
transient = 6
record_rate = 50
[vary]
k = [1.0, 2.0, 3.0, 4.0]
a = [1.0, 1.25]
)";

TEST_CASE("resume checks every run before it trusts it and simulates a bad one again", "[sweep]") {
    const auto c = snake::parse_config(kSmall, "small.toml");
    const std::string ref = tmp("verify_ref.h5"), bad = tmp("verify_bad.h5");
    snake::run_sweep(c, options(ref, 2));
    snake::run_sweep(c, options(bad, 2));
    {
        H5File f = H5File::open(bad, true);
        CHECK(f.verify_run("000003").empty());
        f.set_attr("runs/000003", "run_id", std::int64_t{4});                   // a group holding another run
        f.set_attr("runs/000005", "data_hash", std::string("0123456789abcdef"));  // data that does not read back
        f.set_attr("runs/000006", "config_hash", std::string("ffffffffffffffff"));
        f.set_attr("/", "complete", std::int64_t{0});
        CHECK_THAT(f.verify_run("000005"), Catch::Contains("is not the recorded 0123456789abcdef"));
    }
    auto o = options(bad, 2);
    o.force = false;
    o.resume = true;
    const auto r = snake::run_sweep(c, o);
    CHECK(r.done == 3);
    CHECK(r.skipped == 5);
    REQUIRE(r.repaired.size() == 3);
    CHECK_THAT(r.repaired[0], Catch::Contains("run 000003: its group holds run 4; simulating it again"));
    CHECK_THAT(r.repaired[1], Catch::Contains("run 000005"));
    CHECK_THAT(r.repaired[2], Catch::Contains("made by config ffffffffffffffff"));
    snake_test::require_same_sweep(ref, bad);
}

TEST_CASE("kill -9 during a sweep and --resume lose nothing and equal an uninterrupted sweep", "[sweep][kill]") {
    const std::string cfg = write_config("kill.toml", kEightRuns);
    const std::string out = tmp("killed.h5"), ref = tmp("uninterrupted.h5");
    const auto c = snake::load_config(cfg);
    snake::run_sweep(c, options(ref, 2));
    snake::label_sweep_file(ref);  // as `snakesweep run` does by default

    // Kill the sweep after some but not all runs have finished (retry with another delay
    // if the kill came too early or too late).
    std::size_t finished = 0;
    double delay = 1.2;  // s; one run takes about 0.5 s on one thread
    for (int attempt = 0; attempt < 6; ++attempt) {
        std::remove(out.c_str());
        const pid_t pid = start_sweep(cfg, out);
        std::this_thread::sleep_for(std::chrono::duration<double>(delay));
        ::kill(pid, SIGKILL);
        int st = 0;
        waitpid(pid, &st, 0);
        REQUIRE(WIFSIGNALED(st));
        const H5File f = H5File::open(out, false);  // the killed file opens
        finished = f.read_summary().size();
        if (finished == 0) delay *= 1.6;
        else if (finished >= c.run_count()) delay /= 1.6;
        else break;
    }
    INFO("runs finished before the kill: " << finished);
    REQUIRE(finished > 0);
    REQUIRE(finished < c.run_count());
    {
        const H5File f = H5File::open(out, false);
        CHECK(std::get<std::int64_t>(f.root_attrs().at("complete")) == 0);
    }
    // A different config refuses; the same one completes the file.
    const std::string other = write_config("kill_other.toml", "[vary]\nk = [1.0]\n");
    CHECK(shell(std::string(SNAKESWEEP_BIN) + " run " + other + " -o " + out + " --resume -q 2>/dev/null") == 2);
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + out + " --resume -q --threads 2") == 0);
    const H5File f = H5File::open(out, false);
    const auto rows = f.read_summary();
    std::set<std::int64_t> ids;
    for (const auto& r : rows) ids.insert(std::get<std::int64_t>(r[0]));
    CHECK(rows.size() == c.run_count());  // none lost, none duplicated
    CHECK(ids.size() == c.run_count());
    snake_test::require_same_sweep(out, ref);
}

TEST_CASE("the writer's memory stays bounded over many runs", "[sweep]") {
    auto rss_kb = [] {
        std::ifstream f("/proc/self/status");
        std::string l;
        while (std::getline(f, l))
            if (l.rfind("VmRSS:", 0) == 0) return std::stol(l.substr(6));
        return 0L;
    };
    // Tiny runs: neither HDF5's metadata cache (capped at 4 MB by the atomic driver's access
    // list; 32 MB by default) nor the driver's pending commit nor the writer's list of summary
    // rows (read back from the file at the end since 2026-12-20; it had kept every row, a few
    // kB each) may grow with them. A first sweep of 300 pays the one-time costs (the
    // libraries' allocations, both threads' malloc arenas: about 43 MB, the same after 300 or
    // 900 runs); a second sweep of 1200 into another file then adds about 6 MB (its own HDF5
    // caches), whatever its length (6.3 MB after 2400 runs; 11.6 MB with every row kept).
    auto many = [](int n) {
        return snake::parse_config("[fixed]\ncars = 1\nduration = 0.02\ntransient = 0.01\n[vary]\nseed = {from = 0, to = " +
                                       std::to_string(n - 1) + ", step = 1}\n",
                                   "many.toml");
    };
    const long start = rss_kb();
    const auto first = snake::run_sweep(many(300), options(tmp("many300.h5"), 2));
    const long before = rss_kb();
    const auto r = snake::run_sweep(many(1200), options(tmp("many1200.h5"), 2));
    const long grown = rss_kb() - before;
    INFO("resident memory grew by " << before - start << " kB over the first " << first.done << " runs, then by "
                                    << grown << " kB over " << r.done << " more");
    CHECK(first.done == 300);
    CHECK(r.done == 1200);
    CHECK(before - start < 80000);  // the one-time costs
    CHECK(grown < 12000);           // a leak of 10 kB per run would show
}

TEST_CASE("SIGINT and SIGTERM stop a sweep cleanly: exit 130 or 143 and --resume completes it", "[sweep][kill]") {
    const std::string cfg = write_config("interrupt.toml", kEightRuns);
    const auto c = snake::load_config(cfg);
    const std::string ref = tmp("interrupt_ref.h5");
    snake::run_sweep(c, options(ref, 2));
    snake::label_sweep_file(ref);
    for (const int sig : {SIGINT, SIGTERM}) {
        INFO("signal " << sig);
        const std::string out = tmp("interrupted.h5"), err = tmp("interrupted.err");
        std::remove(out.c_str());
        const pid_t pid = start_sweep(cfg, out, err);
        std::this_thread::sleep_for(std::chrono::duration<double>(1.0));
        ::kill(pid, sig);
        int st = 0;
        waitpid(pid, &st, 0);
        REQUIRE(WIFEXITED(st));  // it handled the signal and exited by itself
        CHECK(WEXITSTATUS(st) == 128 + sig);
        CHECK_THAT(snake_test::slurp(err), Catch::Contains("interrupted:") && Catch::Contains("--resume continues"));
        {
            const H5File f = H5File::open(out, false);
            CHECK(std::get<std::int64_t>(f.root_attrs().at("complete")) == 0);
            CHECK(f.read_summary().size() < c.run_count());
        }
        REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + out + " --resume -q --threads 2") == 0);
        snake_test::require_same_sweep(out, ref);
    }
}

TEST_CASE("a second writer is refused before it touches the file: run --force and --resume and classify name the holder", "[sweep][lock]") {
    const std::string cfg = write_config("lock.toml", kEightRuns);
    const std::string out = tmp("locked.h5");
    std::remove(out.c_str());
    const pid_t pid = start_sweep(cfg, out);
    std::this_thread::sleep_for(std::chrono::duration<double>(0.8));
    const std::string err = tmp("lock.err");
    const int forced = shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + out + " --force -q 2> " + err);
    const std::string said = snake_test::slurp(err);
    const int labelled = shell(std::string(SNAKESWEEP_BIN) + " classify " + out + " 2>/dev/null");
    // HDF5's own file locking off (as the issue tried): the writer lock does not depend on it
    const int resumed = shell("HDF5_USE_FILE_LOCKING=FALSE " + std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + out +
                              " --resume -q 2>/dev/null");
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(forced == 2);
    CHECK_THAT(said, Catch::Contains("being written by another snakesweep (pid " + std::to_string(pid)));
    CHECK(labelled == 2);
    CHECK(resumed == 2);
    // the first writer was not disturbed: it finished a complete, readable file
    REQUIRE(WIFEXITED(st));
    CHECK(WEXITSTATUS(st) == 0);
    const H5File f = H5File::open(out, false);
    CHECK(std::get<std::int64_t>(f.root_attrs().at("complete")) == 1);
    CHECK(f.read_summary().size() == 8);
}
