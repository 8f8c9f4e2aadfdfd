// A sweep file survives a kill at any instant of any write: the fault injector
// (tests/support/fault_shim.c) kills `run`, `classify` and `merge` at each counted call on
// the output in turn (every write, truncate, sync and unlink of the file and its journal),
// and a full disk is simulated by failing writes with ENOSPC. After each fault, the
// documented repair (`--resume`, or the same command again) must give a file equal to the
// uninterrupted one: every /summary row but wall times, every /runs dataset bit for bit.
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/support/cli_server.hpp"
#include "tests/support/fault_run.hpp"
#include "tests/sweeps/same_sweep.hpp"
#include "tests/test_tmp.hpp"

#include <cstdio>
#include <fstream>

using snake_test::tmp;

namespace {

const char* kConfig = "[fixed]\ncars = 1\nduration = 1.5\ntransient = 0.5\n[vary]\nk = [1, 2, 3]\n";

std::string config() {
    const std::string p = tmp("crash.toml");
    std::ofstream(p) << kConfig;
    return p;
}

void remove_output(const std::string& p) {
    for (const std::string& f : {p, p + "-journal", p + ".partial", p + ".partial-journal"}) std::remove(f.c_str());
}

void copy_file(const std::string& from, const std::string& to) {
    remove_output(to);
    std::ofstream(to, std::ios::binary) << std::ifstream(from, std::ios::binary).rdbuf();
}

// The commands of the kill loops run through tests/support/cli_forkserver.cpp, under the fault
// injector (inert until a job sets FAULT_MATCH): each in a fresh forked child calling the
// executable's main, without the dynamic loader's ~25 ms per command. Every command that
// counts calls, makes a reference, and every 16th command of a loop run the executable itself.
snake_test::Outcome snakesweep(std::vector<std::string> args, const snake_test::Fault& f = {}, bool executable = true) {
    static long jobs = 0;
    if (!executable && ++jobs % 16 != 0) {
        static snake_test::CliServer server(FAULT_SHIM);
        std::vector<std::string> env;
        if (!f.match.empty()) {
            env = {"FAULT_MATCH=" + f.match, "FAULT_AT=" + std::to_string(f.at),
                   std::string("FAULT_MODE=") + (f.enospc ? "enospc" : "kill")};
            if (!f.count_file.empty()) env.push_back("FAULT_COUNT_FILE=" + f.count_file);
        }
        const auto o = server.run(args, SNAKESWEEP_TEST_TMP, tmp("crash.log"), tmp("crash.err"), env);
        snake_test::Outcome out;
        out.killed = o.signalled && o.code == SIGKILL;
        out.status = o.signalled ? -1 : o.code;
        return out;
    }
    std::remove(tmp("crash.err").c_str());
    args.insert(args.begin(), SNAKESWEEP_BIN);
    return snake_test::run_with_fault(args, f, tmp("crash.log"));
}
snake_test::Outcome served(const std::vector<std::string>& args, const snake_test::Fault& f = {}) {
    return snakesweep(args, f, false);
}

std::string log_text() { return snake_test::slurp(tmp("crash.log")) + snake_test::slurp(tmp("crash.err")); }

// Calls the shim counts on `match` while args run uninterrupted.
long count_calls(const std::vector<std::string>& args, const std::string& match) {
    const std::string count = tmp("crash.count");
    REQUIRE(snakesweep(args, {match, 0, false, count}).status == 0);
    return snake_test::read_count(count);
}

}  // namespace

TEST_CASE("run killed at every write of its file then --resume gives the uninterrupted sweep", "[kill]") {
    const std::string cfg = config(), ref = tmp("crash_ref.h5"), out = tmp("crash_run.h5");
    remove_output(ref);
    REQUIRE(snakesweep({"run", cfg, "-o", ref, "--threads", "1", "-q"}).status == 0);
    remove_output(out);
    const std::vector<std::string> args = {"run", cfg, "-o", out, "--threads", "1", "-q"};
    const long calls = count_calls(args, "crash_run.h5");
    INFO(calls << " counted calls in an uninterrupted run");
    REQUIRE(calls > 20);
    // Group commits follow the timing (the writer commits whenever no run waits), so a run
    // may write a few times fewer than the counted one: past its last write it is not
    // killed and must have finished; most of the calls must have been kill points.
    long killed = 0;
    for (long n = 1; n <= calls; ++n) {
        INFO("killed at call " << n);
        remove_output(out);
        const auto first = served(args, {"crash_run.h5", n, false, ""});
        if (first.killed) ++killed;
        else REQUIRE(first.status == 0);
        const auto resumed = served({"run", cfg, "-o", out, "--threads", "1", "-q", "--resume"});
        INFO(log_text());
        REQUIRE(resumed.status == 0);
        snake_test::require_same_sweep(ref, out);
        REQUIRE_FALSE(snake_test::exists(out + "-journal"));
    }
    CHECK(killed >= calls * 3 / 4);
}

TEST_CASE("classify killed at every write of its commit leaves a file that classify completes", "[kill]") {
    const std::string cfg = config(), plain = tmp("crash_plain.h5"), ref = tmp("crash_labelled.h5"),
                      out = tmp("crash_classify.h5");
    remove_output(plain);
    REQUIRE(snakesweep({"run", cfg, "-o", plain, "--threads", "1", "-q", "--no-classify"}).status == 0);
    copy_file(plain, ref);
    REQUIRE(snakesweep({"classify", ref}).status == 0);
    copy_file(plain, out);
    const long calls = count_calls({"classify", out}, "crash_classify.h5");
    REQUIRE(calls > 5);
    for (long n = 1; n <= calls; ++n) {
        INFO("killed at call " << n);
        copy_file(plain, out);
        REQUIRE(served({"classify", out}, {"crash_classify.h5", n, false, ""}).killed);
        REQUIRE(served({"export", out, "--csv", "--force", "-o", tmp("crash.csv")}).status == 0);  // it opens and reads
        REQUIRE(served({"classify", out}).status == 0);
        snake_test::require_same_sweep(ref, out);
    }
}

TEST_CASE("merge killed at every write leaves no output or a whole one and merge again completes it", "[kill]") {
    const std::string cfg = config(), s0 = tmp("crash_s0.h5"), s1 = tmp("crash_s1.h5"), ref = tmp("crash_mref.h5"),
                      out = tmp("crash_merged.h5");
    for (const auto& [shard, file] : {std::pair{"0/2", s0}, std::pair{"1/2", s1}}) {
        remove_output(file);
        REQUIRE(snakesweep({"run", cfg, "-o", file, "--threads", "1", "-q", "--shard", shard}).status == 0);
    }
    remove_output(ref);
    REQUIRE(snakesweep({"merge", s0, s1, "-o", ref}).status == 0);
    remove_output(out);
    const long calls = count_calls({"merge", s0, s1, "-o", out}, "crash_merged.h5");
    REQUIRE(calls > 5);
    for (long n = 1; n <= calls; ++n) {
        INFO("killed at call " << n);
        remove_output(out);
        REQUIRE(served({"merge", s0, s1, "-o", out}, {"crash_merged.h5", n, false, ""}).killed);
        if (snake_test::exists(out)) snake_test::require_same_sweep(ref, out);  // whole, or not there at all
        REQUIRE(served({"merge", s0, s1, "-o", out, "--force"}).status == 0);
        snake_test::require_same_sweep(ref, out);
    }
}

TEST_CASE("a full disk stops run with exit status 1 and --resume completes the file once there is space", "[kill]") {
    const std::string cfg = config(), ref = tmp("full_ref.h5"), out = tmp("full_run.h5");
    remove_output(ref);
    REQUIRE(snakesweep({"run", cfg, "-o", ref, "--threads", "1", "-q"}).status == 0);
    remove_output(out);
    const std::vector<std::string> args = {"run", cfg, "-o", out, "--threads", "1", "-q"};
    const long calls = count_calls(args, "full_run.h5");
    for (long n = 1; n <= calls; n += 4) {
        INFO("ENOSPC from call " << n);
        remove_output(out);
        const auto o = served(args, {"full_run.h5", n, true, ""});
        INFO(log_text());
        if (o.status == 0) {  // only calls that need no new space were left (the last unlink)
            snake_test::require_same_sweep(ref, out);
            continue;
        }
        REQUIRE(o.status == 1);  // exited by itself: no crash in HDF5's shutdown
        CHECK_THAT(log_text(), Catch::Contains("No space left on device"));
        CHECK_THAT(log_text(), Catch::Contains("--resume"));
        REQUIRE(served({"run", cfg, "-o", out, "--threads", "1", "-q", "--resume"}).status == 0);
        snake_test::require_same_sweep(ref, out);
    }
}

TEST_CASE("info export and classify --dry-run read a sweep while it runs and the sweep ends as without them", "[kill]") {
    const std::string cfg = tmp("readers.toml"), ref = tmp("readers_ref.h5"), out = tmp("readers_run.h5");
    std::ofstream(cfg) << "[fixed]\ncars = 2\nduration = 20\ntransient = 10\n[vary]\nk = [0.5, 1, 1.5, 2, 2.5, 3]\n";
    remove_output(ref);
    REQUIRE(snakesweep({"run", cfg, "-o", ref, "--threads", "1", "-q"}).status == 0);
    remove_output(out);
    const pid_t writer = fork();
    REQUIRE(writer >= 0);
    if (writer == 0) {
        execl(SNAKESWEEP_BIN, SNAKESWEEP_BIN, "run", cfg.c_str(), "-o", out.c_str(), "--threads", "1", "-q",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    long last_finished = -1;
    int reads = 0, seen_partial = 0;
    for (;;) {
        int st = 0;
        if (waitpid(writer, &st, WNOHANG) == writer) {
            REQUIRE(WIFEXITED(st));
            REQUIRE(WEXITSTATUS(st) == 0);
            break;
        }
        if (!snake_test::exists(out)) continue;
        const std::string json = tmp("readers.json");
        const auto info = snake_test::run_with_fault({SNAKESWEEP_BIN, "info", out, "--json"}, {}, json);
        const std::string text = snake_test::slurp(json);
        if (info.status == 2 && text.find("is empty (its writer has committed nothing yet") != std::string::npos)
            continue;  // before the first commit
        INFO(text);
        REQUIRE(info.status == 0);
        const auto at = text.find("\"finished\": ");
        REQUIRE(at != std::string::npos);
        const long finished = std::stol(text.substr(at + 12));
        CHECK(finished >= last_finished);  // never goes back
        last_finished = finished;
        if (text.find("\"complete\": false") != std::string::npos) ++seen_partial;
        CHECK(snakesweep({"export", out, "--csv", "--force", "-o", tmp("readers.csv")}).status == 0);
        CHECK(snakesweep({"classify", "--dry-run", out}).status == 0);
        ++reads;
    }
    INFO(reads << " reads, " << seen_partial << " of an unfinished file");
    CHECK(seen_partial > 0);
    snake_test::require_same_sweep(ref, out);
}
