// scripts/slurm_array.sh as Slurm would run it (array task variables set by hand): two shards,
// one of them killed and submitted again, merged: the file of a one-process sweep.
#include <catch2/catch.hpp>

#include "tests/sweeps/same_sweep.hpp"
#include "tests/test_tmp.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>

namespace {
using snake_test::slurp;
using snake_test::tmp;
int shell(const std::string& cmd) {
    const int raw = std::system((cmd + " > " + tmp("slurm.txt") + " 2>&1").c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}
std::string task(int i, const std::string& cfg, const std::string& out) {
    return "SNAKESWEEP_BIN=" SNAKESWEEP_BIN " SLURM_ARRAY_TASK_ID=" + std::to_string(i) +
           " SLURM_ARRAY_TASK_COUNT=2 SLURM_CPUS_PER_TASK=1 bash " SNAKESWEEP_SOURCE_DIR "/scripts/slurm_array.sh " + cfg +
           " " + out;
}
}  // namespace

TEST_CASE("a Slurm array of two shards merged equals the one-process sweep", "[scripts]") {
    const std::string cfg = tmp("slurm.toml"), out = tmp("slurm_out"), one = tmp("slurm_one.h5");
    std::ofstream(cfg) << "[fixed]\ncars = 1\nduration = 2\ntransient = 1\n[vary]\nk = [0.5, 1, 1.5, 2, 2.5]\n";
    std::system(("rm -rf " + out).c_str());
    REQUIRE(shell(task(0, cfg, out)) == 0);
    // task 1 submitted twice: the second run resumes its shard file
    REQUIRE(shell(task(1, cfg, out)) == 0);
    REQUIRE(shell(task(1, cfg, out)) == 0);
    CHECK_THAT(slurp(tmp("slurm.txt")), Catch::Contains("--resume"));
    REQUIRE(shell("SNAKESWEEP_BIN=" SNAKESWEEP_BIN " bash " SNAKESWEEP_SOURCE_DIR "/scripts/slurm_array.sh --merge " +
                  out) == 0);
    REQUIRE(shell(std::string(SNAKESWEEP_BIN) + " run " + cfg + " -o " + one + " -q --force") == 0);
    snake_test::require_same_sweep(out + "/sweep.h5", one);
    // outside an array job it says so
    CHECK(shell("bash " SNAKESWEEP_SOURCE_DIR "/scripts/slurm_array.sh " + cfg + " " + out) != 0);
    CHECK_THAT(slurp(tmp("slurm.txt")), Catch::Contains("not an array task"));
}
