// `snakesweep simulate` end to end: a good run writes the HDF5 layout; bad input gets a
// message naming the flag, exit status 2, and no output file.
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

namespace {
using snake_test::tmp;
using snake_test::exists;
struct Result {
    int status;
    std::string err;
};
Result run(const std::string& args) {
    const std::string err = tmp("stderr.txt");
    const std::string cmd = std::string(SNAKESWEEP_BIN) + " " + args + " > /dev/null 2> " + err;
    const int raw = std::system(cmd.c_str());
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}
}  // namespace

TEST_CASE("simulate writes one run and a one-row summary", "[cli]") {
    const std::string out = tmp("sim_ok.h5");
    std::remove(out.c_str());
    const auto r = run("simulate --cars 3 --k 2 --a 1 --slope 0.05 --duration 2 --reverse -o " + out);
    REQUIRE(r.status == 0);
    const auto f = snake::out::H5File::open(out, false);
    std::size_t rows = 0, cols = 0;
    f.read_array("runs/000000/omega", &rows, &cols);
    CHECK(rows == 201);
    CHECK(cols == 6);
    f.read_array("runs/000000/joint_yaw", &rows, &cols);
    CHECK(cols == 2);
    const auto a = f.attrs("runs/000000");
    CHECK(std::get<double>(a.at("k")) == 2.0);
    CHECK(std::get<double>(a.at("reverse")) == 1.0);
    CHECK(std::get<double>(a.at("slope")) == 0.05);
    CHECK(std::get<double>(a.at("transient")) == 2.0 * 2.0 / 3.0);  // default_transient(duration)
    const auto rows_ = f.read_summary();
    CHECK(rows_.size() == 1);
    // refuses to overwrite without --force
    const auto again = run("simulate --duration 1 -o " + out);
    CHECK(again.status == 2);
    CHECK_THAT(again.err, Catch::Contains("--force"));
    CHECK(run("simulate --duration 0.5 --force -o " + out).status == 0);
}

TEST_CASE("bad input gets a clear message naming the flag and exit status 2 and no output file", "[cli]") {
    struct Case {
        const char* args;
        const char* says;
    };
    const Case cases[] = {
        {"--bogus 3", "--bogus"},
        {"--body-mass -1", "--body-mass"},
        {"--cars 0", "--cars"},
        {"--k abc", "--k"},
        {"--slope 2", "--slope"},
        {"--cars 2.5", "--cars"},
        {"--car-k 1,2", "--car-k"},
        {"--wall 1,2,x,0", "--wall"},
        {"--transient 10 --duration 5", "--transient"},
        {"--tau 0", "--tau"},
        {"--cars 3 --k 0 --car-k 2,2,2", "--car-k: gives k per car, and --k gives it for every car"},
        {"--cars 2 --car-body-mass 1,-1", "--car-body-mass"},
        {"--box 1,2", "--box"},
        {"--wall 1,2,-3,0", "--wall: length must be > 0"},
        {"--preset quick", "--preset: unknown preset 'quick'; expected one of: default, reference, fastest"},
    };
    for (const Case& c : cases) {
        const std::string out = tmp("bad.h5");
        std::remove(out.c_str());
        const auto r = run(std::string("simulate ") + c.args + " -o " + out);
        INFO(c.args << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.says));
        CHECK(!exists(out));
        CHECK(!exists(out + ".partial"));
    }
    CHECK(run("simulate --duration 1").status == 2);  // no -o
    CHECK(run("").status == 2);                        // no sub-command
}

TEST_CASE("--help lists the flags with units and defaults", "[cli]") {
    const std::string out = tmp("help.txt");
    const std::string cmd = std::string(SNAKESWEEP_BIN) + " simulate --help > " + out;
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string help = ss.str();
    CHECK_THAT(help, Catch::Contains("--k NUMBER"));
    CHECK_THAT(help, Catch::Contains("[N]"));
    CHECK_THAT(help, Catch::Contains("(default 0.05"));
    CHECK_THAT(help, Catch::Contains("--reverse"));
    CHECK_THAT(help, Catch::Contains("--wall"));
    CHECK_THAT(help, Catch::Contains("--car-wheel-mass"));  // every car field has a per-car flag
}

TEST_CASE("the preset reference on the command line sets its values first, a flag overrides one, and the record says what ran", "[cli]") {
    const std::string out = tmp("preset.h5");
    std::remove(out.c_str());
    REQUIRE(run("simulate --preset reference --solver-iterations 12 --duration 0.5 -q -o " + out).status == 0);
    const auto f = snake::out::H5File::open(out, false);
    const auto a = f.attrs("runs/000000");
    CHECK(std::get<double>(a.at("dt")) == 0.001);
    CHECK(std::get<double>(a.at("solver_iterations")) == 12);
    CHECK_THAT(std::get<std::string>(f.root_attrs().at("config")), Catch::Contains("--preset reference"));
}

TEST_CASE("the recorded command line re-runs the same simulation", "[cli]") {
    const std::string a = tmp("cl_a.h5"), b = tmp("cl_b.h5");
    std::remove(a.c_str());
    std::remove(b.c_str());
    REQUIRE(run("simulate --cars 2 --k 1.23456789 --reverse --duration 0.5 --car-wheel-mass 0.1,0.1234567891 "
                "--wall 2,0,1,1.5707963267948966 -q -o " + a).status == 0);
    const std::string cli = std::get<std::string>(snake::out::H5File::open(a, false).root_attrs().at("config"));
    CHECK_THAT(cli, Catch::Contains("--k 1.23456789"));
    CHECK_THAT(cli, Catch::Contains("--reverse"));
    CHECK_THAT(cli, !Catch::Contains("--reverse 1"));
    CHECK_THAT(cli, Catch::Contains("--car-wheel-mass 0.1,0.1234567891"));
    REQUIRE(cli.rfind("snakesweep simulate", 0) == 0);
    REQUIRE(run(cli.substr(std::string("snakesweep ").size()) + " -q -o " + b).status == 0);
    const auto ha = std::get<std::string>(snake::out::H5File::open(a, false).attrs("runs/000000").at("record_hash"));
    const auto hb = std::get<std::string>(snake::out::H5File::open(b, false).attrs("runs/000000").at("record_hash"));
    CHECK(ha == hb);
}

TEST_CASE("simulate --model-tests stores the model's exponent and prints it as JSON", "[cli]") {
    const std::string out = tmp("sim_model.h5"), json = tmp("sim_model.json");
    std::remove(out.c_str());
    const std::string cmd = std::string(SNAKESWEEP_BIN) +
                            " simulate --cars 2 --k 2 --duration 6 --transient 2 --model-tests --model-pairs 3"
                            " --model-max-horizon 2 --json -o " + out + " > " + json;
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream in(json);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    CHECK_THAT(text, Catch::StartsWith("{\"status\": \"ok\""));
    CHECK_THAT(text, Catch::Contains("\"model_tests\": {\"lyapunov\": {\"exponent\": "));
    CHECK_THAT(text, Catch::Contains("\"cross_distance\": {\"nu\": "));
    const auto f = snake::out::H5File::open(out, false);
    const auto a = f.attrs("runs/000000");
    CHECK(a.count("model_lyapunov"));
    CHECK(a.count("model_cross_label"));
    std::size_t rows = 0, cols = 0;
    f.read_array("runs/000000/model_lyapunov_running", &rows, &cols);
    CHECK(rows == 8);  // (6 - 2) s / 0.5 s
    f.read_array("runs/000000/model_cross_distance", &rows, &cols);
    CHECK(rows == 3);
    CHECK(cols == 2);
}
