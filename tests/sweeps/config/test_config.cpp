// Sweep configs: grid expansion (counts, order, zip, log spacing, float endpoints) and
// bad configs with file, line, key and what was expected.
#include "engine/parameters.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/config/config_toml.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

#include <cmath>

using snake::ConfigError;
using snake::parse_config;

namespace {
snake::SweepConfig parse(const std::string& text) { return parse_config(text, "test.toml"); }
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST_CASE("a step range includes its floating-point endpoint", "[config]") {
    const auto v = snake::expand_step(0, 1, 0.1);
    REQUIRE(v.size() == 11);
    CHECK(v.front() == 0.0);
    CHECK(v.back() == Approx(1.0));
    CHECK(snake::expand_step(0.3, 0.6, 0.02).size() == 16);
    CHECK(snake::expand_step(1, 0, -0.25) == std::vector<double>{1, 0.75, 0.5, 0.25, 0});
    CHECK(snake::expand_step(2, 2, 1).size() == 1);
    CHECK(snake::expand_step(0, 1, 0.3).size() == 4);  // 0, 0.3, 0.6, 0.9: 1.0 is not on the grid
}

TEST_CASE("num ranges are linear or logarithmic with exact endpoints", "[config]") {
    const auto lin = snake::expand_num(0.5, 2.0, 4, false);
    CHECK(lin == std::vector<double>{0.5, 1.0, 1.5, 2.0});
    const auto lg = snake::expand_num(0.01, 1.0, 5, true);
    REQUIRE(lg.size() == 5);
    CHECK(lg.front() == 0.01);
    CHECK(lg.back() == 1.0);
    for (std::size_t i = 1; i < lg.size(); ++i) CHECK(lg[i] / lg[i - 1] == Approx(std::sqrt(std::sqrt(100.0))));
    CHECK(snake::expand_num(3, 7, 1, false) == std::vector<double>{3});
}

TEST_CASE("runs are the cartesian product in file order with the last axis fastest", "[config]") {
    const auto c = parse(R"(
[fixed]
cars = 3
[vary]
k = [0.5, 1, 5]
a = {from = 0.5, to = 2, step = 0.5}
reverse = [false, true]
)");
    CHECK(c.run_count() == 3 * 4 * 2);
    CHECK(c.swept() == std::vector<std::string>{"k", "a", "reverse"});
    CHECK(c.swept_values(0) == std::vector<double>{0.5, 0.5, 0});
    CHECK(c.swept_values(1) == std::vector<double>{0.5, 0.5, 1});
    CHECK(c.swept_values(2) == std::vector<double>{0.5, 1.0, 0});
    CHECK(c.swept_values(23) == std::vector<double>{5, 2.0, 1});
    const auto s = c.run_spec(9);  // k index 1, a index 0, reverse 1
    CHECK(s.car.k == 1.0);
    CHECK(s.controller.a == 0.5);
    CHECK(s.controller.reverse);
    CHECK(s.cars == 3);
    CHECK(s.numerics.duration == snake::kSweepDuration);  // sweep defaults
    CHECK(s.numerics.transient == snake::default_transient(snake::kSweepDuration));
    CHECK(c.warnings.empty());
}

TEST_CASE("zip groups vary together as one axis", "[config]") {
    const auto c = parse(R"(
[[zip]]
a = [0.5, 1.0, 1.0]
k = [0.5, 1.0, 5.0]
[vary]
seed = {from = 0, to = 1, step = 1}
tau = {from = 0.01, to = 1, num = 3, log = true}
)");
    CHECK(c.run_count() == 3 * 2 * 3);
    CHECK(c.swept() == std::vector<std::string>{"a", "k", "seed", "tau"});
    const auto last = c.swept_values(17);
    CHECK(last[0] == 1.0);
    CHECK(last[1] == 5.0);
    CHECK(last[2] == 1.0);
    CHECK(last[3] == 1.0);
    CHECK(c.swept_values(1)[3] == Approx(0.1));
}

TEST_CASE("the config hash follows the resolved config and not the text", "[config]") {
    const auto a = parse("[vary]\nk = [1, 2]\n");
    const auto b = parse("# a comment\n[vary]\nk = [1.0, 2.0]\n");
    const auto c = parse("[vary]\nk = [1, 3]\n");
    CHECK(a.hash == b.hash);
    CHECK(a.hash != c.hash);
}

TEST_CASE("obstacles and per-car lists in a config", "[config]") {
    const auto c = parse(R"(
[fixed]
cars = 3
car_k = [2, 0.3, 2]
[[walls]]
x = 3.0
length = 8
angle = 1.5707963
[[boxes]]
x = 1.0
y = 0.5
[[ramps]]
x = 4
angle = 1.5707963
[[ramps]]
x = 0
y = -2
angle = -1.5707963
grade = 0.2
)");
    const auto s = c.run_spec(0);
    REQUIRE(s.per_car.size() == 1);
    CHECK(s.car_at(1).k == 0.3);
    CHECK(s.car_at(2).k == 2);
    REQUIRE(s.arena.walls.size() == 1);
    CHECK(s.arena.walls[0].x == 3.0);
    CHECK(s.arena.walls[0].thickness == 0.3);  // default kept
    REQUIRE(s.arena.boxes.size() == 1);
    CHECK(s.arena.boxes[0].mass == 0.3);
    REQUIRE(s.arena.ramps.size() == 2);
    CHECK(s.arena.ramps[0].x == 4);
    CHECK(s.arena.ramps[0].grade == 0.1);  // default kept
    CHECK(s.arena.ramps[1].y == -2);
    CHECK(s.arena.ramps[1].grade == 0.2);
}

TEST_CASE("the transient defaults to 2/3 of each run's duration", "[config]") {
    const auto c = parse("[vary]\nduration = [300, 60]\n");
    CHECK(c.run_spec(0).numerics.transient == 200.0);
    CHECK(c.run_spec(1).numerics.transient == 40.0);
    CHECK(parse("[fixed]\ntransient = 10\n").run_spec(0).numerics.transient == 10.0);
}

TEST_CASE("a short statistics window draws a warning", "[config]") {
    const auto c = parse("[fixed]\nduration = 60\ntransient = 40\n");
    REQUIRE(c.warnings.size() == 1);
    CHECK_THAT(c.warnings[0], Catch::Contains("settle"));
}

TEST_CASE("a config that sets nothing says it is one run of the defaults", "[config]") {
    for (const char* text : {"", "# nothing\n", "name = \"x\"\n", "[classify]\nmodel_tests = \"off\"\n", "[fixed]\n"}) {
        const auto c = parse(text);
        INFO(text);
        CHECK(c.run_count() == 1);
        REQUIRE(c.warnings.size() == 1);
        CHECK_THAT(c.warnings[0], Catch::Contains("test.toml: sets no parameter") && Catch::Contains("one run of the defaults"));
    }
    CHECK(parse("[fixed]\ncars = 1\n").warnings.empty());
    CHECK(parse("preset = \"reference\"\n").warnings.empty());
    CHECK(parse_config("", "test.toml", "reference").warnings.empty());
}

TEST_CASE("a preset sets its values first and [fixed] and [vary] override them", "[config]") {
    const snake::SimSpec defaults;
    CHECK(defaults.numerics.dt == 0.002);  // the default is the faithful 2 ms step
    CHECK(parse("preset = \"default\"\n").run_spec(0).numerics.dt == defaults.numerics.dt);
    const auto reference = parse("preset = \"reference\"\n");
    CHECK(reference.run_spec(0).numerics.dt == 0.001);
    CHECK(reference.run_spec(0).numerics.solver_iterations == 10);
    CHECK(reference.hash != parse("").hash);  // a different run, a different config
    // the older names run as they did: fast was the 2 ms step, faithful the 1 ms defaults
    CHECK(parse("preset = \"fast\"\n").hash == parse("").hash);
    CHECK(parse("preset = \"faithful\"\n").hash == reference.hash);
    const auto fastest = parse("preset = \"fastest\"\n");
    CHECK(fastest.run_spec(0).numerics.dt == 0.004);
    CHECK(fastest.run_spec(0).numerics.solver_iterations == 8);
    const auto mixed = parse("preset = \"reference\"\n[fixed]\nsolver_iterations = 12\n[vary]\ndt = [0.001, 0.0015]\n");
    CHECK(mixed.run_spec(0).numerics.solver_iterations == 12);
    CHECK(mixed.run_spec(0).numerics.dt == 0.001);
    CHECK(mixed.run_spec(1).numerics.dt == 0.0015);
    // every value of every preset is a parameter within its range
    for (const snake::Preset& p : snake::presets())
        for (const auto& [name, v] : p.values) {
            INFO(p.name << ": " << name);
            const snake::ParamInfo* info = snake::find_parameter(name);
            REQUIRE(info);
            CHECK(snake::check_parameter(*info, v).empty());
        }
}

TEST_CASE("bad configs name the file and the line and the key and what was expected", "[config]") {
    struct Case {
        const char* text;
        const char* says;
    };
    const Case cases[] = {
        {"[fixed]\ncars = 5\nbogus = 1\n", "test.toml:3: key 'fixed.bogus': unknown parameter"},
        // a whole number beyond 2^53 is refused, not rounded into the range (seed's maximum is 2^53)
        {"[fixed]\nseed = 9007199254740993\n", "test.toml:2: key 'fixed.seed': expected a whole number of at most 2^53"},
        {"[vary]\nseed = [1, -9223372036854775807]\n", "key 'vary.seed': expected a whole number of at most 2^53"},
        // a list of one kind: [false, true, 1] is a slip
        {"[vary]\nreverse = [false, true, 1]\n", "test.toml:2: key 'vary.reverse': a list of one kind of value: an integer among booleans"},
        {"[vary]\nk = [1, true]\n", "key 'vary.k': a list of one kind of value: a boolean among numbers"},
        {"[vary]\nkk = [1]\n", "test.toml:2: key 'vary.kk': unknown parameter"},
        {"colour = 3\n", "test.toml:1: key 'colour': unknown key"},
        // a misspelt key gets the closest one
        {"[fixed]\nduraton = 60\n", "test.toml:2: key 'fixed.duraton': unknown parameter; did you mean 'duration'? expected one of:"},
        {"[vary]\ncar_kk = [1]\n", "test.toml:2: key 'vary.car_kk': unknown parameter; did you mean 'car_k'?"},
        {"[fxed]\ncars = 5\n", "test.toml:1: key 'fxed': unknown key; did you mean 'fixed'?"},
        {"[[ramps]]\nx = 1\ngrdae = 0.1\n", "test.toml:3: key 'ramps.grdae': unknown key; did you mean 'grade'?"},
        {"[adaptive]\nlevel = 2\n", "test.toml:2: key 'adaptive.level': unknown key; did you mean 'levels'?"},
        {"[fixed]\nk = \"two\"\n", "test.toml:2: key 'fixed.k': expected a number, got a string"},
        {"[vary]\nk = []\n", "test.toml:2: key 'vary.k': empty list"},
        {"[vary]\nk = {from = 1, to = 2, num = 0}\n", "key 'vary.k.num': empty range"},
        {"[vary]\nk = {from = 1, to = 2, step = -0.1}\n", "key 'vary.k.step': has the wrong sign"},
        {"[vary]\nk = {from = 1, to = 2, step = 0}\n", "key 'vary.k.step': must not be 0"},
        {"[fixed]\ncars = 0\n", "test.toml:2: key 'fixed.cars': must be a whole number >= 1"},
        {"[vary]\nk = [1, -2]\n", "test.toml:2: key 'vary.k': must be >= 0"},
        {"[vary]\nk = {from = -1, to = 1, step = 0.5}\n", "key 'vary.k': range value -1: must be >= 0"},
        {"[fixed]\nk = = 2\n", "test.toml:2: TOML syntax error"},
        {"[[zip]]\na = [1, 2]\nk = [1, 2, 3]\n", "test.toml:3: key 'zip.k': a zip group's lists must have equal lengths"},
        {"[vary]\nk = {from = 1, to = 2}\n", "key 'vary.k': range needs exactly one of 'step' and 'num'"},
        {"[vary]\nk = {from = 0, to = 2, num = 3, log = true}\n", "log range needs from > 0"},
        {"[fixed]\ncars = 2\ncar_k = [1, 2, 3]\n", "test.toml:3: key 'fixed.car_k': needs one value per car (2)"},
        {"[fixed]\ncars = 2\ncar_k = [1, -2]\n", "test.toml:3: key 'fixed.car_k': must be >= 0"},
        {"[fixed]\ncars = 2\ncar_colour = [1, 2]\n", "test.toml:3: key 'fixed.car_colour': unknown per-car list"},
        {"[fixed]\ncars = 2\ncar_k = [1, 2]\n[vary]\nk = [0, 1]\n",
         "test.toml:3: key 'fixed.car_k': gives k per car, and vary.k (line 5) sweeps it"},
        {"[fixed]\ncars = 2\ncar_body_mass = [1, 2]\n[[zip]]\nbody_mass = [0.5, 1]\na = [1, 2]\n",
         "key 'fixed.car_body_mass': gives body_mass per car, and zip.body_mass (line 5) sweeps it"},
        {"[fixed]\ncars = 2\nk = 5\ncar_k = [2, 2]\n", "test.toml:4: key 'fixed.car_k': gives k per car, and fixed.k (line 3)"},
        {"[fixed]\nk = 5\n[vary]\nk = [1, 2]\n", "test.toml:2: key 'fixed.k': is also swept (vary.k at line 4)"},
        {"[vary]\nk = [1, 2]\n[[zip]]\nk = [1, 2]\na = [1, 2]\n", "key 'zip.k': is swept twice (also vary.k at line 2)"},
        {"[fixed]\ncar_k = [1, 2, 3, 4, 5]\n[vary]\ncars = [5, 6]\n", "cannot be combined with a swept 'cars'"},
        {"[[walls]]\nx = 1\nlength = -2\n", "test.toml:3: key 'walls.length': must be > 0"},
        {"[[ramps]]\nx = 1\ngrade = 0\n", "test.toml:3: key 'ramps.grade': must be > 0"},
        {"[[ramps]]\nx = 1\nslope = 0.1\n", "test.toml:3: key 'ramps.slope': unknown key; expected one of: x, y, angle, grade"},
        {"[vary]\nk = {from = 0, to = 1, step = nan}\n", "key 'vary.k.step': expected a finite number"},
        {"[vary]\nk = {from = 0, to = nan, step = 0.1}\n", "key 'vary.k.to': expected a finite number"},
        {"[vary]\nk = {from = 0, to = 1, step = 1e-11}\n", "test.toml:2: key 'vary.k.step': gives 100000000001 values; an axis holds at most 1000000"},
        {"[vary]\nk = {from = 0, to = 1, num = 100000000}\n", "test.toml:2: key 'vary.k.num': expected num <= 1000000"},
        {"[vary]\nk = {from = 0, to = 1, num = 65536}\na = {from = 0, to = 1, num = 65536}\ntau = {from = 0.1, to = 1, num = 65536}\n",
         "test.toml:4: key 'tau': the grid has more than 1000000000000 runs"},
        {"[fixed]\nduration = 100\ntransient = 200\n", "test.toml:3: key 'fixed.transient': must be shorter than duration"},
        {"[fixed]\ntransient = 100\n[vary]\nduration = [300, 50]\n", "key 'fixed.transient': run 1: must be shorter than duration"},
        {"[fixed]\nreverse = 3\n", "key 'fixed.reverse': expected true or false"},
        {"preset = \"quick\"\n", "test.toml:1: key 'preset': unknown preset 'quick'; expected one of: default, reference, fastest"},
        {"preset = 2\n", "test.toml:1: key 'preset': expected one of: default, reference, fastest (a string), got"},
    };
    for (const Case& c : cases) {
        const std::string e = error_of(c.text);
        INFO(c.text << "-> " << e);
        CHECK_THAT(e, Catch::Contains(c.says));
    }
}

TEST_CASE("a directory given as the config is refused", "[config]") {
    CHECK_THROWS_WITH(snake::load_config("/tmp"), Catch::Contains("/tmp: not a config file"));
}

TEST_CASE("an unreadable config file is an error naming it", "[config]") {
    CHECK_THROWS_WITH(snake::load_config("/nonexistent/dir/x.toml"),
                      Catch::Contains("/nonexistent/dir/x.toml: cannot read the config file"));
}

TEST_CASE("a [continuation] table is read, hashed and checked with file:line:key", "[config][continuation]") {
    const std::string ok =
        "[fixed]\ncars = 5\n[vary]\nk = [2, 1.2, 0.2]\n[continuation]\nparameter = \"slope\"\n"
        "values = {from = 0, to = 0.1, step = 0.01}\nthere_and_back = false\nsettle = 30\nwindow = 10\n";
    const auto c = parse_config(ok, "c.toml");
    REQUIRE(c.has_continuation);
    CHECK(c.continuation.parameter == "slope");
    CHECK(c.continuation.stop == 0.1);
    CHECK(c.continuation.step == 0.01);
    CHECK_FALSE(c.continuation.there_and_back);
    CHECK(c.continuation.settle == 30);
    CHECK(c.continuation.warmup == 120);  // the default
    CHECK(c.run_count() == 3);             // the cases
    std::string other = ok;
    other.replace(other.find("settle = 30"), 11, "settle = 40");
    CHECK(parse_config(other, "c.toml").hash != c.hash);  // part of the config's identity
    auto fails = [](const std::string& text, const std::string& says) {
        INFO(text);
        CHECK_THROWS_WITH(parse_config(text, "c.toml"), Catch::Contains(says));
    };
    fails("[continuation]\nparameter = \"cars\"\nvalues = {from = 0, to = 1, step = 1}\n",
          "c.toml:2: key 'continuation.parameter': expected \"slope\", \"k\" or \"a\"");
    fails("[continuation]\nparameter = \"slope\"\n", "c.toml:1: key 'continuation.values': missing");
    fails("[continuation]\nvalues = {from = 0, to = 0.1}\n", "key 'continuation.values': missing 'step'");
    fails("[continuation]\nvalues = {from = 0, to = 0.1, step = 0}\n", "continuation.values.step': must be > 0");
    fails("[continuation]\nvalues = {from = 0, to = 3, step = 0.1}\n", "key 'continuation.values': slope: must be");
    fails("[continuation]\nvalues = {from = 0, to = 0.1, step = 0.01}\nspeed = 3\n", "c.toml:3: key 'continuation.speed': unknown key");
    fails("[continuation]\nvalues = {from = 0, to = 0.1, step = 0.01}\nwindow = 100\n", "continuation.window");
    fails("[fixed]\nslope = 0.02\n[continuation]\nparameter = \"slope\"\nvalues = {from = 0, to = 0.1, step = 0.01}\n",
          "c.toml:3: key 'continuation.parameter': slope is ramped by [continuation]");
}

TEST_CASE("a [classify] table asks for model tests and is part of the config's identity", "[config]") {
    using snake::ModelTests;
    const std::string base = "[vary]\nk = [1, 2]\n";
    const auto plain = parse(base);
    // the default: the model tests on the residual runs, without the cross-distance test
    CHECK(plain.model_tests == ModelTests::residual);
    CHECK_FALSE(plain.model_options.cross_distance);
    const auto c = parse(base + "[classify]\nmodel_tests = true\nmodel_pairs = 5\nmodel_interval = 0.25\n"
                                "model_max_horizon = 8\ncross_distance = false\n");
    CHECK(c.model_tests == ModelTests::all);
    CHECK(c.model_options.pairs == 5);
    CHECK(c.model_options.interval == 0.25);
    CHECK(c.model_options.max_horizon == 8);
    CHECK_FALSE(c.model_options.cross_distance);
    CHECK(c.hash != plain.hash);
    // "all" (or true) runs the cross-distance test unless told not to; "residual" only if told to
    CHECK(parse(base + "[classify]\nmodel_tests = \"all\"\n").model_options.cross_distance);
    CHECK(parse(base + "[classify]\nmodel_tests = true\n").hash == parse(base + "[classify]\nmodel_tests = \"all\"\n").hash);
    CHECK_FALSE(parse(base + "[classify]\nmodel_tests = \"residual\"\n").model_options.cross_distance);
    CHECK(parse(base + "[classify]\nmodel_tests = \"residual\"\n").hash == plain.hash);
    CHECK(parse(base + "[classify]\ncross_distance = true\n").hash != plain.hash);
    const auto off = parse(base + "[classify]\nmodel_tests = \"off\"\n");
    CHECK(off.model_tests == ModelTests::off);
    CHECK(parse(base + "[classify]\nmodel_tests = false\n").hash == off.hash);
    CHECK(off.hash != plain.hash);  // the runs hold other things
    CHECK_THROWS_WITH(parse(base + "[classify]\nmodel_test = true\n"),
                      Catch::Contains("test.toml:4") && Catch::Contains("classify.model_test") &&
                          Catch::Contains("expected model_tests"));
    CHECK_THROWS_WITH(parse(base + "[classify]\nmodel_pairs = 2\n"), Catch::Contains("from 3 to 1000"));
    CHECK_THROWS_WITH(parse(base + "[classify]\nmodel_tests = 1\n"), Catch::Contains("\"residual\" (the default), \"all\" or \"off\""));
    CHECK_THROWS_WITH(parse(base + "[classify]\nmodel_tests = \"some\"\n"),
                      Catch::Contains("test.toml:4") && Catch::Contains("found \"some\""));
    // multivariate labels: a labelling choice, not part of the identity
    const auto mv = parse(base + "[classify]\nmultivariate = true\n");
    CHECK(mv.multivariate_labels);
    CHECK_FALSE(plain.multivariate_labels);
    CHECK(mv.hash == plain.hash);
    CHECK_THROWS_WITH(parse(base + "[classify]\nmultivariate = \"yes\"\n"),
                      Catch::Contains("classify.multivariate") && Catch::Contains("true or false"));
}

TEST_CASE("record: the datasets each run keeps (the labels' always) or all and a name not known refused", "[config][record]") {
    const auto plain = snake::parse_config("[fixed]\ncars = 2\n", "r.toml");
    CHECK(plain.record == snake::default_record());
    CHECK(std::find(plain.record.begin(), plain.record.end(), "phi") == plain.record.end());
    const auto some = snake::parse_config("record = [\"phi\", \"pose\"]\n[fixed]\ncars = 2\n", "r.toml");
    CHECK(some.record == std::vector<std::string>{"t", "omega", "phi", "joint_yaw", "pose"});  // the record's order
    const auto all = snake::parse_config("record = \"all\"\n[fixed]\ncars = 2\n", "r.toml");
    CHECK(all.record == snake::record_dataset_names());
    CHECK(some.hash != plain.hash);
    CHECK(all.hash != plain.hash);
    try {
        snake::parse_config("record = [\"pase\"]\n", "r.toml");
        FAIL("no error");
    } catch (const snake::ConfigError& e) {
        CHECK_THAT(e.what(), Catch::Contains("r.toml:1: key 'record': unknown dataset 'pase'; did you mean 'pose'?"));
    }
    try {
        snake::parse_config("record = 3\n", "r.toml");
        FAIL("no error");
    } catch (const snake::ConfigError& e) {
        CHECK_THAT(e.what(), Catch::Contains("r.toml:1: key 'record': expected a list of dataset names or \"all\""));
    }
}
