// Labelling a sweep file (sweeps/file/label_sweep.hpp): the labels do not depend on the
// number of threads that compute them, and runs whose labels are known are not read again.
#include "sweeps/file/label_sweep.hpp"

#include "output/h5_file.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/run/driver.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

using snake::out::H5File;
using snake_test::tmp;

namespace {

// Nine runs: a resting one-car train (k = 0), straight ones and a 3-car train that swings.
const char* kRuns = R"(
[fixed]
duration = 3
transient = 1
record_rate = 50
[vary]
k = [0.0, 1.0, 3.0]
cars = [1, 2, 3]
)";

std::string sweep(const std::string& name) {
    const std::string cfg = tmp(name + ".toml"), out = tmp(name + ".h5");
    std::ofstream(cfg) << kRuns;
    snake::SweepOptions o;
    o.output = out;
    o.threads = 2;
    o.force = true;
    o.progress = false;
    snake::run_sweep(snake::load_config(cfg), o);
    return out;
}

}  // namespace

TEST_CASE("a sweep's labels are the same on one thread and on three, and known labels are not computed again", "[sweeps][labels]") {
    const std::string one = sweep("label_threads_1"), three = sweep("label_threads_3");
    CHECK(snake::label_sweep_file(one, snake::cls::RobotThresholds{}, false, 1) == 9);
    CHECK(snake::label_sweep_file(three, snake::cls::RobotThresholds{}, false, 3) == 9);
    const auto a = H5File::open(one, false).read_summary(), b = H5File::open(three, false).read_summary();
    const auto cols = H5File::open(one, false).summary_columns();
    REQUIRE(a.size() == b.size());
    std::size_t label = cols.size(), wall = cols.size();
    for (std::size_t c = 0; c < cols.size(); ++c) {
        if (cols[c].name == "label") label = c;
        if (cols[c].name == "wall_time") wall = c;
    }
    REQUIRE(label < cols.size());
    for (std::size_t r = 0; r < a.size(); ++r)
        for (std::size_t c = 0; c < cols.size(); ++c) {
            if (c == wall) continue;  // the only column that depends on the machine
            INFO("row " << r << ", column " << cols[c].name);
            const double* x = std::get_if<double>(&a[r][c]);
            const double* y = std::get_if<double>(&b[r][c]);
            if (x && y && std::isnan(*x)) CHECK(std::isnan(*y));  // not measured in either
            else CHECK(a[r][c] == b[r][c]);
        }
    // labels_of_sweep_file: what label_sweep_file wrote, and a known label taken as given
    std::map<std::int64_t, std::string> written;
    for (const auto& row : a) written[std::get<std::int64_t>(row[0])] = std::get<std::string>(row[label]);
    const auto computed = snake::labels_of_sweep_file(three, snake::cls::RobotThresholds{}, false, 2);
    REQUIRE(computed.size() == 9);
    for (const auto& [id, l] : computed) CHECK(l == written.at(id));
    const std::map<std::int64_t, std::string> known = {{4, "taken as known"}};
    for (const auto& [id, l] : snake::labels_of_sweep_file(three, snake::cls::RobotThresholds{}, false, 2, &known))
        CHECK(l == (id == 4 ? std::string("taken as known") : written.at(id)));
}
