// The expectations file of `kc --check` (sweeps/config/kc_expect.hpp): what it reads, and its
// errors with file, line and key.
#include "sweeps/config/kc_expect.hpp"

#include "sweeps/config/config.hpp"

#include <catch2/catch.hpp>

using snake::parse_kc_expectations;

namespace {
std::string error_of(const std::string& text) {
    try {
        parse_kc_expectations(text, "e.toml");
    } catch (const snake::ConfigError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("an expectations file: cases with keys, options, intervals and a preset", "[sweeps][kc_expect]") {
    const auto cases = parse_kc_expectations(R"(# two cases
[[case]]
name = "5 cars"
cars = 5
a = 1.25
tol = 0.01
trial = 80
start = [0.1, 0.12]
cycle = {value = 0.1, rel = 0.05}

[[case]]
name = "one car, reference"
preset = "reference"
cars = 1
car_body_mass = [2]
slope = 0.01
start = [0.3, 0.4]
)",
                                             "e.toml");
    REQUIRE(cases.size() == 2);
    const auto& a = cases[0];
    CHECK(a.name == "5 cars");
    CHECK(a.line == 2);
    CHECK(a.spec.cars == 5);
    CHECK(a.spec.controller.a == 1.25);
    CHECK(a.options.tol == 0.01);
    CHECK(a.options.criterion.trial == 80);
    CHECK(a.options.criterion.settle == 60);  // the default
    CHECK(a.options.cycle);
    CHECK((a.start->lo == 0.1 && a.start->hi == 0.12));
    CHECK(a.cycle->lo == Approx(0.095));
    CHECK(a.cycle->hi == Approx(0.105));
    const auto& b = cases[1];
    CHECK(b.preset == "reference");
    CHECK(b.spec.numerics.dt == 0.001);  // the preset's
    CHECK(b.spec.arena.slope == 0.01);
    REQUIRE(b.spec.per_car.size() == 1);
    CHECK(b.spec.per_car[0].values == std::vector<double>{2});
    CHECK_FALSE(b.options.cycle);  // no cycle expected: no continuation
    CHECK(b.start->text() == "[0.3, 0.4] N");
    CHECK(a.hash_hex() != b.hash_hex());
    CHECK(a.hash_hex().size() == 16);
    CHECK(a.hash_hex() == parse_kc_expectations("[[case]]\nname = \"x\"\ncars = 5\na = 1.25\ntol = 0.01\ntrial = 80\n"
                                                "start = [0.1, 0.12]\ncycle = {value = 0.1, rel = 0.05}\n",
                                                "other.toml")[0]
                              .hash_hex());  // the resolved case, not its name or file
}

TEST_CASE("expectations with a mistake are refused with file, line, key and what was expected", "[sweeps][kc_expect]") {
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\ncarz = 5\nstart = [0.1, 0.2]\n"),
               Catch::Contains("e.toml:3: key 'case[0].carz': unknown key; did you mean 'cars'?"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nk = 1\nstart = [0.1, 0.2]\n"),
               Catch::Contains("e.toml:3: key 'case[0].k': k is what kc searches"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nduration = 10\nstart = [0.1, 0.2]\n"),
               Catch::Contains("e.toml:3: key 'case[0].duration': a kc trial's length is trial, settle and window"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\ncars = 0\nstart = [0.1, 0.2]\n"), Catch::Contains("e.toml:3: key 'case[0].cars': "));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\n"), Catch::Contains("e.toml:1: key 'case[0].start': missing"));
    CHECK_THAT(error_of("[[case]]\ncars = 2\nstart = [0.1, 0.2]\n"), Catch::Contains("e.toml:1: key 'case[0].name': missing"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nstart = [0.3, 0.2]\n"), Catch::Contains("e.toml:3: key 'case[0].start': expected 0 <= lo <= hi"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nstart = [0.3]\n"), Catch::Contains("expected [lo, hi]"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nstart = {value = 0.3, rell = 0.1}\n"),
               Catch::Contains("e.toml:3: key 'case[0].start.rell': unknown key; did you mean 'rel'?"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nstart = {value = 0.3, rel = 2}\n"), Catch::Contains("expected a fraction"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\nstart = [0.1, 0.2]\n[[case]]\nname = \"x\"\nstart = [0.1, 0.2]\n"),
               Catch::Contains("e.toml:4: key 'case[1].name': 'x' names the case of line 1 too"));
    CHECK_THAT(error_of("[[cases]]\nname = \"x\"\n"), Catch::Contains("e.toml:1: key 'cases': unknown table; did you mean 'case'?"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\ntol = 0\nstart = [0.1, 0.2]\n"), Catch::Contains("key 'case[0].tol'"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\npreset = \"fasst\"\nstart = [0.1, 0.2]\n"), Catch::Contains("e.toml:3: key 'case[0].preset'"));
    CHECK_THAT(error_of("[[case]]\nname = \"x\"\ncars = 2\ncar_k = [1, 2]\nstart = [0.1, 0.2]\n"), Catch::Contains("e.toml:4: key 'case[0].car_k': k is what kc searches"));
    CHECK_THAT(error_of("[[case]\n"), Catch::Contains("e.toml:1: not valid TOML"));
    CHECK_THAT(error_of(""), Catch::Contains("e.toml: no [[case]] table"));
}
