// `snakesweep keys` lists every parameter, and docs/config.md carries the same table.
#include "engine/parameters.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <fstream>
#include <sstream>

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
