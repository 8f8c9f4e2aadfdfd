// A config's text against the limits checked before the TOML library parses it.
#include "sweeps/config/config_toml.hpp"
#include "sweeps/config/toml_limits.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace snake;

namespace {
std::string dotted(std::size_t parts) {
    std::string k = "a";
    for (std::size_t i = 1; i < parts; ++i) k += ".a";
    return k;
}
}  // namespace

TEST_CASE("a dotted key of more parts than the limit is refused before parsing, with its line", "[config]") {
    const TomlLimitProblem deep = toml_limit_problem("name = \"x\"\n\n" + dotted(50000) + " = 1\n");
    CHECK(deep.line == 3);
    CHECK_THAT(deep.message, Catch::Contains("dotted key of more than 64 parts"));
    CHECK(toml_limit_problem(dotted(kMaxKeyParts) + " = 1\n").line == 0);
    CHECK(toml_limit_problem(dotted(kMaxKeyParts + 1) + " = 1\n").line == 1);
    // a table header and an array of tables count the same way
    CHECK(toml_limit_problem("[" + dotted(100) + "]\n").line == 1);
    CHECK(toml_limit_problem("[[" + dotted(100) + "]]\n").line == 1);
    // spaces around the dots and quoted parts are parts too
    CHECK(toml_limit_problem("a . \"b\" . 'c' . " + dotted(70) + " = 1\n").line == 1);
}

TEST_CASE("dots in strings, comments and numbers are not key parts", "[config]") {
    const std::string many_dots(5000, '.');
    CHECK(toml_limit_problem("name = \"" + many_dots + "\"\n").line == 0);
    CHECK(toml_limit_problem("name = '" + many_dots + "'\n").line == 0);
    CHECK(toml_limit_problem("name = \"\"\"\n" + many_dots + "\n\"\"\"\n").line == 0);
    CHECK(toml_limit_problem("# " + many_dots + "\nk = [0.5, 1.5, 2.5e-3]\n").line == 0);
    CHECK(toml_limit_problem("a = \"say \\\"" + many_dots + "\\\"\"\n").line == 0);
}

TEST_CASE("an over-long key and an over-large config are refused", "[config]") {
    const TomlLimitProblem key = toml_limit_problem("x = 1\n" + std::string(5000, 'k') + " = 1\n");
    CHECK(key.line == 2);
    CHECK_THAT(key.message, Catch::Contains("more than 1024 characters"));
    const TomlLimitProblem big = toml_limit_problem(std::string(kMaxConfigBytes + 1, '\n'));
    CHECK(big.line == 1);
    CHECK_THAT(big.message, Catch::Contains("16 MiB"));
}

TEST_CASE("parse_config reports a limit as a config error with file and line", "[config]") {
    try {
        parse_config("name = \"deep\"\n" + dotted(50000) + " = 1\n", "deep.toml");
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK_THAT(e.what(), Catch::Contains("deep.toml:2") && Catch::Contains("64 parts"));
    }
}
