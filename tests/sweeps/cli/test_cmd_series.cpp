// `snakesweep series` on files: labels with evidence, JSON, and bad input with exit status 2.
#include <catch2/catch.hpp>

#include <random>

#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"
#include "tests/test_tmp.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using snake_test::tmp;

namespace {
struct Result {
    int status;
    std::string out, err;
};
using snake_test::slurp;
Result series(const std::string& args) {
    const std::string cmd = std::string(SNAKESWEEP_BIN) + " series " + args + " > " + tmp("s_out.txt") + " 2> " + tmp("s_err.txt");
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(tmp("s_out.txt")), slurp(tmp("s_err.txt"))};
}
std::string write_csv(const std::string& name, const std::string& header, const std::vector<double>& x, double dt) {
    std::ofstream o(tmp(name));
    o.precision(17);
    if (!header.empty()) o << header << "\n";
    for (std::size_t i = 0; i < x.size(); ++i) o << dt * i << "," << x[i] << "\n";
    return tmp(name);
}
}  // namespace

TEST_CASE("series labels a CSV column and takes dt from the time column", "[cli][classify]") {
    const std::string f = write_csv("henon.csv", "time,x", snake::cls::reference::henon(6000), 0.5);
    const auto r = series(f + " --column x");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("label         chaotic"));
    CHECK_THAT(r.out, Catch::Contains("dt = 0.5"));
    const auto j = series(f + " --json");
    REQUIRE(j.status == 0);
    CHECK_THAT(j.out, Catch::Contains("\"label\": \"chaotic\""));
    CHECK_THAT(j.out, Catch::Contains("\"lyapunov\": 0.8"));  // 0.419 per step / 0.5 per time unit = 0.84
    REQUIRE(series(f + " --curve " + tmp("curve.csv")).status == 0);
    const std::string curve = slurp(tmp("curve.csv"));
    CHECK_THAT(curve, Catch::Contains("step,time,rosenstein,in_fit,kantz"));
    CHECK(std::count(curve.begin(), curve.end(), '\n') > 5);
    const auto tail = series(f + " --from 1000");  // 2000 of the 6000 samples left out
    CHECK_THAT(tail.out, Catch::Contains("(4000 points"));
    const auto noise = series(write_csv("noise.csv", "t,value", snake::cls::reference::white(4000), 1.0));
    CHECK_THAT(noise.out, Catch::Contains("label         noise"));
    // no exponent where none is meaningful: n/a with the reason, the fit only as a diagnostic
    CHECK_THAT(noise.out, Catch::Contains("lyapunov      n/a (noise") && Catch::Contains("diagnostic    divergence-curve fit"));
    const auto nj = series(tmp("noise.csv") + " --json");
    CHECK_THAT(nj.out, Catch::Contains("\"lyapunov\": null") && Catch::Contains("\"lyapunov_note\": \"not applicable: noise"));
    CHECK_THAT(nj.out, Catch::Contains("\"diagnostic_divergence_fit\": "));
    CHECK_THAT(j.out, Catch::Contains("\"lyapunov_note\": null"));  // chaotic: the exponent stands
    CHECK_THAT(j.out, Catch::Contains("\"divergence_resolved\": true") && Catch::Contains("\"divergence_range\": "));
    // Henon's exponent is the model's: the divergence was not checked in a wider embedding
    CHECK_THAT(j.out, Catch::Contains("\"divergence_check_exponent\": null"));
    // a map is not oversampled: no noise level is claimed, nothing is filtered
    CHECK_THAT(r.out, Catch::Contains("noise         not estimated (the series is not oversampled)"));
    CHECK_THAT(j.out, Catch::Contains("\"noise\": {\"estimated\": false, \"level\": null"));
}

TEST_CASE("series reports the measurement noise of a noisy flow and what it did about it", "[cli][classify]") {
    std::vector<double> x = snake::cls::reference::lorenz(20000, 0.01);  // 58 mean periods: an exponent needs 50
    std::mt19937 g(3);
    std::normal_distribution<double> n(0, 1);
    for (double& v : x) v += 0.05 * 7.9 * n(g);  // about 5 % of x's standard deviation (7.9)
    const std::string f = write_csv("lorenz_noisy.csv", "t,x", x, 0.01);
    const auto r = series(f);
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("noise         4.") || Catch::Contains("noise         5."));
    CHECK_THAT(r.out, Catch::Contains("before fit    simple nonlinear noise reduction (Schreiber), 3 passes"));
    const auto j = series(f + " --json");
    CHECK_THAT(j.out, Catch::Contains("\"noise\": {\"estimated\": true, \"level\": "));
    CHECK_THAT(j.out, Catch::Contains("\"method\": \"simple nonlinear noise reduction"));
    // chaotic from the divergence: its slope checked with two delays more
    CHECK_THAT(r.out, Catch::Contains("label         chaotic"));
    CHECK_THAT(r.out, Catch::Contains("; 4 coordinates, ") && Catch::Contains(" with 6)"));  // the noise keeps m = 4 (clean: 3)
    CHECK_THAT(j.out, Catch::Contains("\"divergence_check_dimension\": 6,"));
    // no local maps of a noisy series
    CHECK_THAT(r.out, Catch::Contains("local maps    not tried: measurement noise"));
    CHECK_THAT(j.out, Catch::Contains("\"mean_periods\": 51."));  // the noisy crossings: 51.5 (at least 50 for an exponent)
}

TEST_CASE("series refuses bad input with a clear message and exit status 2", "[cli][classify]") {
    std::ofstream(tmp("empty.csv")) << "";
    std::ofstream(tmp("text.csv")) << "t,x\n0,1\n1,abc\n";
    std::ofstream(tmp("nan.csv")) << "t,x\n0,1\n1,nan\n";
    std::ofstream(tmp("hex.csv")) << "t,x\n0,1\n1,0x10\n";
    std::ofstream(tmp("inf.csv")) << "t,x\n0,1\n1,inf\n";
    std::ofstream(tmp("backwards.csv")) << "t,x\n0,1\n2,2\n1,3\n";
    write_csv("constant.csv", "t,x", std::vector<double>(1000, 3.0), 1.0);
    write_csv("short.csv", "t,x", snake::cls::reference::white(40), 1.0);
    struct Case {
        std::string args, says;
    };
    const Case cases[] = {
        {tmp("no_such_file.csv"), "no_such_file.csv: no such file"},
        {tmp("empty.csv"), "empty"},
        {tmp("henon.csv") + " --column nope", "no column 'nope'"},
        {tmp("text.csv"), "text.csv:3: column 'x': 'abc' is not a number"},
        // strtod's hexadecimal floats are no CSV numbers (0x10 was read as 16)
        {tmp("hex.csv"), "hex.csv:3: column 'x': '0x10' is not a number"},
        {tmp("nan.csv"), "NaN or Inf"},
        {tmp("inf.csv"), "NaN or Inf"},
        {tmp("constant.csv"), "constant"},
        {tmp("short.csv"), "too few points"},
        {tmp("backwards.csv"), "backwards.csv:4: the time column is not increasing"},
        {tmp("henon.csv") + " --from nan", "--from nan: expected a finite number"},
        {tmp("one_car.h5") + ":/runs/000000/joint_yaw", "the dataset holds no values"},
    };
    // a one-car run has no joints: its joint_yaw dataset has zero columns
    REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " simulate --cars 1 --duration 0.2 -q --force -o " +
                         tmp("one_car.h5")).c_str()) == 0);
    write_csv("henon.csv", "time,x", snake::cls::reference::henon(3000), 1.0);
    for (const Case& c : cases) {
        const auto r = series(c.args);
        INFO(c.args << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(c.says));
    }
}

TEST_CASE("series --json holds no NaN: a number that is not finite is null", "[cli][classify]") {
    // a sine: its exponent is not computed as finite in every field; whatever is missing
    // must be null, never nan
    std::vector<double> x;
    for (int i = 0; i < 4000; ++i) x.push_back(1e160 * std::sin(0.05 * i));
    write_csv("sine_big.csv", "t,x", x, 0.01);
    const auto r = series(tmp("sine_big.csv") + " --json");
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, !Catch::Contains("nan"));
    CHECK_THAT(r.out, !Catch::Contains("inf"));
    CHECK_THAT(r.out, Catch::Contains("\"label\": \"periodic\""));
    CHECK_THAT(r.out, Catch::Contains("\"lyapunov\": null") && Catch::Contains("not applicable: line spectrum"));
}

TEST_CASE("series --columns labels several columns together in a mixed embedding", "[cli][classify]") {
    auto l96 = snake::lorenz96_twin(10);
    l96->advance_reference(50);
    std::ofstream csv(tmp("l96.csv"));
    csv << "t,x0,x3,x6\n";
    for (int i = 0; i < 4000; ++i) {
        l96->advance_reference(0.05);
        const auto o = l96->observable(false);
        csv << 0.05 * i << "," << o[0] << "," << o[3] << "," << o[6] << "\n";
    }
    csv.close();
    const auto r = series(tmp("l96.csv") + " --columns x0,x3,x6");
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("series        x0, x3, x6 (3 columns, 4000 points, dt = 0.05)"));
    CHECK_THAT(r.out, Catch::Contains("label         undetermined"));  // chaos not shown: the exponent is not resolved
    CHECK_THAT(r.out, Catch::Contains("because       chaos not shown"));
    CHECK_THAT(r.out, Catch::Contains("embedding     mixed: lags "));
    CHECK_THAT(r.out, Catch::Contains("multivariate IAAFT surrogates"));
    // deterministic, but 3 of 10 coordinates leave the neighbours too far apart for an exponent
    CHECK_THAT(r.out, Catch::Contains("lyapunov      n/a (not resolved: the nearest neighbours are only"));
    CHECK_THAT(r.out, Catch::Contains("times closer than unrelated points)"));
    const auto j = series(tmp("l96.csv") + " --columns x0,x3,x6 --json");
    CHECK_THAT(j.out, Catch::Contains("\"columns\": [\"x0\", \"x3\", \"x6\"]") && Catch::Contains("\"kind\": \"mixed\""));
    CHECK_THAT(j.out, Catch::Contains("\"lyapunov\": null") && Catch::Contains("\"lyapunov_note\": \"not resolved: "));
    CHECK_THAT(j.out, Catch::Contains("\"divergence_resolved\": false"));
    CHECK(series(tmp("l96.csv") + " --columns x0").status == 2);              // one column: --column
    CHECK(series(tmp("l96.csv") + " --columns x0,x3 --column x6").status == 2);
    const auto bad = series(tmp("l96.csv") + " --columns x0,nope");
    CHECK(bad.status == 2);
    CHECK_THAT(bad.err, Catch::Contains("no column 'nope'"));
    CHECK(series(tmp("l96.csv") + " --columns x0,x0").status == 2);
}

TEST_CASE("series refuses thresholds outside what they can mean", "[cli][series]") {
    std::vector<double> x(500);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.1 * static_cast<double>(i));
    const std::string f = write_csv("thresholds.csv", "t,x", x, 0.1);
    for (const char* bad : {"--line-share 5", "--line-share 0", "--fixedpoint-tail -1", "--surrogate-margin 0", "--surrogate-margin 2"}) {
        const auto r = series(f + " " + bad);
        INFO(bad << ": " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains(std::string(bad).substr(0, std::string(bad).find(' '))));
    }
    CHECK(series(f + " --line-share 1 --fixedpoint-tail 0 --surrogate-margin 1").status == 0);
}

TEST_CASE("series checks the time axis of a CSV and of an HDF5 file alike", "[cli][series]") {
    std::vector<double> x(2000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.3 * static_cast<double>(i)) + 0.5 * std::sin(0.3 * 1.618 * i);
    // a UTF-8 byte-order mark before the header: the time column is still found
    {
        std::ofstream o(tmp("bom.csv"));
        o << "\xEF\xBB\xBFt,x\n";
        for (std::size_t i = 0; i < x.size(); ++i) o << 0.05 * i << "," << x[i] << "\n";
    }
    const auto bom = series(tmp("bom.csv") + " --json");
    INFO(bom.err);
    CHECK(bom.status == 0);
    CHECK_THAT(bom.out, Catch::Contains("\"dt\": 0.0"));  // the time column's 0.05 (to rounding), not 1
    // two time columns: which one is meant?
    {
        std::ofstream o(tmp("two_times.csv"));
        o << "t,time,x\n";
        for (std::size_t i = 0; i < x.size(); ++i) o << 0.05 * i << "," << 0.1 * i << "," << x[i] << "\n";
    }
    const auto two = series(tmp("two_times.csv"));
    CHECK(two.status == 2);
    CHECK_THAT(two.err, Catch::Contains("two time columns, 't' and 'time'"));
    // a time column that is not evenly spaced: refused, or taken as evenly spaced at --dt with a warning
    {
        std::ofstream o(tmp("uneven.csv"));
        o << "t,x\n";
        double t = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            o << t << "," << x[i] << "\n";
            t += i % 2 ? 0.04 : 0.06;
        }
    }
    const auto uneven = series(tmp("uneven.csv"));
    CHECK(uneven.status == 2);
    CHECK_THAT(uneven.err, Catch::Contains("not evenly spaced") && Catch::Contains("give --dt"));
    const auto given = series(tmp("uneven.csv") + " --dt 0.05");
    CHECK(given.status == 0);
    CHECK_THAT(given.err, Catch::Contains("the rows taken as evenly spaced at --dt"));
    // an HDF5 run whose t is NaN, decreasing or constant: refused, never dt = 1 without a word
    REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " simulate --cars 2 --duration 4 -q --force -o " + tmp("t_axis.h5")).c_str()) == 0);
    REQUIRE(series(tmp("t_axis.h5") + ":/runs/000000/omega --column 0").status == 0);
    // a column by the name the dataset stores (its attribute columns), or by index: the same series
    const auto by_name = series(tmp("t_axis.h5") + ":/runs/000000/omega --column car1_left --json");
    const auto by_index = series(tmp("t_axis.h5") + ":/runs/000000/omega --column 2 --json");
    REQUIRE(by_name.status == 0);
    CHECK_THAT(by_name.out, Catch::Contains("\"series\": \"/runs/000000/omega[car1_left]\""));
    CHECK(by_name.out == by_index.out);
    const auto unknown = series(tmp("t_axis.h5") + ":/runs/000000/omega --column car9_left");
    CHECK(unknown.status == 2);
    CHECK_THAT(unknown.err, Catch::Contains("car0_left, car0_right, car1_left, car1_right") && Catch::Contains("car9_left"));
    for (const char* edit : {"t[5] = float('nan')", "t[5] = t[4] - 1", "t[:] = 1.0"}) {
        REQUIRE(std::system((std::string(SNAKESWEEP_BIN) + " simulate --cars 2 --duration 4 -q --force -o " + tmp("t_bad.h5")).c_str()) == 0);
        const std::string py = std::string("/usr/bin/python3 -c \"import h5py; f = h5py.File('") + tmp("t_bad.h5") +
                               "', 'r+'); t = f['runs/000000/t']; " + edit + "\"";
        REQUIRE(std::system(py.c_str()) == 0);
        const auto r = series(tmp("t_bad.h5") + ":/runs/000000/omega --column 0");
        INFO(edit << ": " << r.err);
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("the time axis"));
    }
}
