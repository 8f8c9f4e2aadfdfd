// `snakesweep keys` lists every parameter, and docs/config.md carries the same table; every
// sub-command's --help shows an example.
#include "engine/parameters.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {
using snake_test::slurp;
}  // namespace

TEST_CASE("the key reference in docs/config.md is the one the program prints", "[cli][docs]") {
    const std::string out = snake_test::tmp("keys.md");
    REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " keys --markdown > " + out).c_str()) == 0);
    const std::string table = slurp(out);
    for (const snake::ParamInfo& p : snake::parameter_table()) CHECK_THAT(table, Catch::Contains(std::string("| `") + p.name + "` |"));
    const std::string doc = slurp(std::string(SNAKESWEEP_SOURCE_DIR) + "/docs/config.md");
    INFO("regenerate with: build/sweeps/snakesweep keys --markdown (the end of docs/config.md)");
    CHECK_THAT(doc, Catch::Contains(table));
}

TEST_CASE("every sub-command's --help has an example line", "[cli]") {
    for (const char* sub : {"simulate", "run", "export", "merge", "keys", "wheel", "wheel fixpoints", "wheel bifurcations",
                            "wheel cycles", "wheel portrait", "wheel curves", "series", "classify", "info", "kc", "continuation", "report"}) {
        INFO(sub);
        const std::string out = snake_test::tmp("help.txt");
        const int raw = std::system((std::string(SNAKESWEEP_BIN) + " " + sub + " --help > " + out + " 2>&1").c_str());
        CHECK(WIFEXITED(raw));
        CHECK(WEXITSTATUS(raw) == 0);
        const std::string text = snake_test::slurp(out);
        CHECK_THAT(text, Catch::Contains("Example: snakesweep " + std::string(sub)));
        CHECK_THAT(text, Catch::Contains("Usage:") || Catch::Contains("Usage"));
    }
}

TEST_CASE("the README's table of the main parameters is the one the program prints", "[cli][docs]") {
    // The README and docs/config.md describe a parameter in the program's words only, and
    // no page gives k or a the other's meaning (k is the rod's spring constant, a the gain).
    const std::string out = snake_test::tmp("keys_main.md");
    const std::string command = std::string(SNAKESWEEP_BIN) + " keys --only cars,k,a,slope,tau,duration,transient,dt,seed --markdown";
    REQUIRE(std::system((command + " > " + out).c_str()) == 0);
    const std::string table = slurp(out);
    CHECK_THAT(table, Catch::Contains("| `k` | N | 2 |"));
    const std::string readme = slurp(std::string(SNAKESWEEP_SOURCE_DIR) + "/README.md");
    INFO("regenerate with: " + command);
    CHECK_THAT(readme, Catch::Contains(table));
    // --only refuses a name that is no parameter, with the closest one
    const int raw = std::system((std::string(SNAKESWEEP_BIN) + " keys --only kk > " + out + " 2>&1").c_str());
    CHECK(WEXITSTATUS(raw) == 2);
    CHECK_THAT(slurp(out), Catch::Contains("--only: no parameter 'kk'; did you mean 'k'?"));
}

TEST_CASE("keys says the defaults the program applies and lists the label table", "[cli]") {
    const std::string out = snake_test::tmp("keys_defaults.txt");
    REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " keys --only transient > " + out).c_str()) == 0);
    CHECK_THAT(slurp(out), Catch::Contains("2/3 of duration"));  // what simulate and run use where none is given
    REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " keys --labels > " + out).c_str()) == 0);
    const std::string text = slurp(out);
    // every label in physical order, with its colour and what it claims
    std::size_t at = 0;
    for (const char* l : {"stationary", "oscillating", "straight", "meandering", "irregular", "chaotic", "diverged", "error"}) {
        const std::size_t here = text.find(std::string(l) + " ", at);
        INFO(l);
        REQUIRE(here != std::string::npos);
        at = here + 1;
    }
    CHECK_THAT(text, Catch::Contains("#") && Catch::Contains("chaos not shown"));
    REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " keys --labels --json > " + out).c_str()) == 0);
    CHECK_THAT(slurp(out), Catch::StartsWith("[") && Catch::Contains("{\"name\": \"irregular\", \"colour\": \"#") &&
                               Catch::Contains("\"hatch\": \"//\""));
    // --json is the label table's (with --labels)
    const int raw = std::system((std::string(SNAKESWEEP_BIN) + " keys --json > " + out + " 2>&1").c_str());
    CHECK(WEXITSTATUS(raw) == 2);
    CHECK_THAT(slurp(out), Catch::Contains("--labels"));
}
