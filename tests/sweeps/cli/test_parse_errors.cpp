// A command line that does not parse (sweeps/cli/parse_errors.hpp): the sub-command named, an
// unknown flag with the closest known one, bad input's exit status, nothing written.
#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <cstdio>

namespace {
using Result = snake_test::CommandResult;
Result run(const std::string& args) { return snake_test::run_snakesweep(args, "parse_errors"); }
}  // namespace

TEST_CASE("an unknown flag names its sub-command and the closest flag it has", "[cli]") {
    const std::string out = snake_test::tmp("never.h5");
    std::remove(out.c_str());
    const Result r = run("simulate --duraton 5 -o " + out);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith("snakesweep simulate: error: unknown flag --duraton; did you mean --duration?"));
    CHECK_THAT(r.err, Catch::Contains("Run 'snakesweep simulate --help' for its flags."));
    CHECK_FALSE(snake_test::exists(out));
    // a nested sub-command, a flag with its value after '=', one close to nothing
    CHECK_THAT(run("wheel bifurcations --aa 1").err,
               Catch::StartsWith("snakesweep wheel bifurcations: error: unknown flag --aa; did you mean --a?"));
    CHECK_THAT(run("run x.toml --thread=2").err, Catch::Contains("unknown flag --thread; did you mean --threads?"));
    const Result far = run("simulate --colour red -o " + out);
    CHECK(far.status == 2);
    CHECK_THAT(far.err, Catch::Contains("unknown flag --colour\n"));
    // arguments that are no flag, and CLI11's own messages, with the sub-command named
    CHECK_THAT(run("simulate 5 6 -o " + out).err, Catch::StartsWith("snakesweep simulate: error: arguments it does not take: 5 6"));
    const Result missing = run("simulate --k");
    CHECK(missing.status == 2);
    CHECK_THAT(missing.err, Catch::StartsWith("snakesweep simulate: error: --k"));
}
