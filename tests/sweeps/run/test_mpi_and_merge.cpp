// Many machines: the MPI path with two ranks, and shards joined by `merge`, each give the
// file of a one-process sweep; merge refuses shards of different configs.
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/sweeps/same_sweep.hpp"
#include "tests/test_tmp.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

using snake::out::H5File;
using snake_test::exists;
using snake_test::tmp;

namespace {

const char* kConfig = R"(
[fixed]
cars = 3
duration = 3
transient = 1
record_rate = 50
[vary]
k = [1.0, 2.5]
a = [1.0, 1.5, 2.0]
)";

int shell(const std::string& cmd) {
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string bin() { return SNAKESWEEP_BIN; }

}  // namespace

TEST_CASE("the MPI path with two ranks writes the file of a one-process sweep", "[sweep][mpi]") {
    const std::string cfg = tmp("mpi.toml"), one = tmp("mpi_one.h5"), two = tmp("mpi_two.h5");
    std::ofstream(cfg) << kConfig;
    REQUIRE(shell(bin() + " run " + cfg + " -o " + one + " --force -q 2>/dev/null") == 0);
    const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
                               "mpirun -np 2 ";
#ifdef SNAKESWEEP_WITH_MPI
    REQUIRE(shell(mpirun + bin() + " run " + cfg + " -o " + two + " --force -q 2>/dev/null") == 0);
    snake_test::require_same_sweep(one, two);
    CHECK(snake::out::H5File::open(two, false).read_summary().size() == 6);
    // rank 0 refuses an existing file without --force, and every rank stops
    CHECK(shell(mpirun + bin() + " run " + cfg + " -o " + two + " -q 2>/dev/null") != 0);
    // rank 0 hands a worker its next run before it writes the one received: the workers'
    // wait is the hand-over's, far below the writing time
    const std::string log = tmp("mpi_run.log");
    REQUIRE(shell(mpirun + bin() + " run " + cfg + " -o " + two + " --force 2>" + log) == 0);
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto w = text.find("(writing "), v = text.find("waiting on the writer ");
    INFO(text);
    REQUIRE(w != std::string::npos);
    REQUIRE(v != std::string::npos);
    const double writing = std::atof(text.c_str() + w + 9), waiting = std::atof(text.c_str() + v + 22);
    CHECK(writing > 0);
    CHECK(waiting < 0.5 * writing);
    // every rank simulates: rank 0 too, beside writing (it only wrote before)
    const auto own = text.find(" runs simulated by rank 0");
    REQUIRE(own != std::string::npos);
    const auto from = text.rfind(' ', text.rfind(" of the ", own) - 1);
    CHECK(std::atoi(text.c_str() + from + 1) > 0);
    // the run limit on every rank, from the axes' sizes: a 10^12-run grid is refused at once
    // (each rank under a 1 GB address-space limit), no file written
    const std::string huge = tmp("mpi_huge.toml"), huge_out = tmp("mpi_huge.h5");
    std::ofstream(huge) << "[vary]\nk = {from = 0, to = 20, num = 1000000}\na = {from = 0.1, to = 1, num = 1000000}\n";
    std::remove(huge_out.c_str());
    const std::string huge_log = tmp("mpi_huge.log");
    CHECK(shell("ulimit -v 1000000; " + mpirun + bin() + " run " + huge + " -o " + huge_out + " --yes 2>" + huge_log) != 0);
    std::ifstream hin(huge_log);
    const std::string said((std::istreambuf_iterator<char>(hin)), std::istreambuf_iterator<char>());
    INFO(said);
    CHECK(said.find("the grid has 1000000000000 runs") != std::string::npos);
    CHECK(!snake_test::exists(huge_out));
#else
    // Built without MPI: under mpirun it refuses instead of writing one file from N processes.
    CHECK(shell(mpirun + bin() + " run " + cfg + " -o " + two + " --force -q 2>/dev/null") != 0);
#endif
}

#ifdef SNAKESWEEP_WITH_MPI  // (without MPI, the test above checks that mpirun is refused)
TEST_CASE("SIGTERM to mpirun stops an MPI sweep cleanly and --resume completes it", "[sweep][mpi][kill]") {
    const std::string cfg = tmp("mpi_term.toml"), ref = tmp("mpi_term_ref.h5"), out = tmp("mpi_term.h5"),
                      err = tmp("mpi_term.err");
    std::ofstream(cfg) << "[fixed]\ncars = 3\nduration = 80\ntransient = 40\nearly_stop = false\n"
                          "[vary]\nk = [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4]\n";
    REQUIRE(shell(bin() + " run " + cfg + " -o " + ref + " --force -q 2>/dev/null") == 0);
    std::remove(out.c_str());
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        std::freopen(err.c_str(), "w", stderr);
        setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
        setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
        setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);
        execlp("mpirun", "mpirun", "-np", "3", SNAKESWEEP_BIN, "run", cfg.c_str(), "-o", out.c_str(), "-q",
               static_cast<char*>(nullptr));
        _exit(127);
    }
    // The signal goes in once the sweep is under way: rank 0 has created the file (its
    // handler is installed just after), then a few of the 8 runs (each about 1.3 s of one
    // core, full length) finish. Polled, not a fixed delay: MPI start-up under a loaded test
    // run can take seconds, and a signal during start-up kills the ranks before any handler.
    for (int i = 0; i < 600 && !snake_test::exists(out); ++i) usleep(50000);
    REQUIRE(snake_test::exists(out));
    usleep(1500000);
    REQUIRE(waitpid(pid, nullptr, WNOHANG) == 0);  // still running: the signal interrupts it
    ::kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    const std::string text = snake_test::slurp(err);
    INFO(text);
    CHECK_THAT(text, Catch::Contains("interrupted:") && Catch::Contains("--resume continues"));
    REQUIRE(shell(bin() + " run " + cfg + " -o " + out + " --resume -q 2>/dev/null") == 0);
    snake_test::require_same_sweep(ref, out);
}
#endif

TEST_CASE("two shards merged equal the one-process sweep and merge refuses mixed configs", "[sweep][merge]") {
    const std::string cfg = tmp("merge.toml"), one = tmp("merge_one.h5"), s0 = tmp("s0.h5"), s1 = tmp("s1.h5"),
                      merged = tmp("merged.h5");
    std::ofstream(cfg) << kConfig;
    REQUIRE(shell(bin() + " run " + cfg + " -o " + one + " --force -q 2>/dev/null") == 0);
    REQUIRE(shell(bin() + " run " + cfg + " -o " + s0 + " --shard 0/2 --force -q 2>/dev/null") == 0);
    REQUIRE(shell(bin() + " run " + cfg + " -o " + s1 + " --shard 1/2 --force -q 2>/dev/null") == 0);
    REQUIRE(shell(bin() + " merge " + s1 + " " + s0 + " -o " + merged + " --force 2>/dev/null") == 0);
    snake_test::require_same_sweep(one, merged);
    CHECK(std::get<std::int64_t>(H5File::open(merged, false).root_attrs().at("complete")) == 1);

    // One shard alone: the merge reports the missing runs; --resume completes the file.
    const std::string partial = tmp("partial.h5");
    REQUIRE(shell(bin() + " merge " + s0 + " -o " + partial + " --force 2> " + tmp("merge_err.txt")) == 0);
    std::ifstream err(tmp("merge_err.txt"));
    const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, Catch::Contains("3 of 6 runs missing: 1 3 5"));
    REQUIRE(shell(bin() + " run " + cfg + " -o " + partial + " --resume -q 2>/dev/null") == 0);
    snake_test::require_same_sweep(one, partial);

    // Shards of another config, and a shard given twice, are refused.
    const std::string other_cfg = tmp("other.toml"), other = tmp("other_shard.h5"), bad = tmp("bad_merge.h5");
    std::ofstream(other_cfg) << std::string(kConfig) + "seed = [7]\n";
    REQUIRE(shell(bin() + " run " + other_cfg + " -o " + other + " --shard 1/2 --force -q 2>/dev/null") == 0);
    std::remove(bad.c_str());
    CHECK(shell(bin() + " merge " + s0 + " " + other + " -o " + bad + " 2>/dev/null") == 2);
    CHECK(shell(bin() + " merge " + s0 + " " + s0 + " -o " + bad + " 2>/dev/null") == 2);
    CHECK(!exists(bad));
}
