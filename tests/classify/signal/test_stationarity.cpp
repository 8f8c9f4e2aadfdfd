// The stationarity test: a trend in any of its three statistics is found, a stationary
// chaotic or noisy record is not flagged, a record too short is not tested.
#include "classify/signal/stationarity.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "classify/exponents/lyapunov.hpp"
#include "classify/testing/reference_series.hpp"

using snake::cls::mean_period;
using snake::cls::stationarity_test;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("a chirp, a growing amplitude and a drifting mean are not stationary", "[classify][stationarity]") {
    std::vector<double> chirp(20000), growing(20000), drifting(20000);
    for (std::size_t i = 0; i < chirp.size(); ++i) {
        const double t = 0.01 * static_cast<double>(i);
        chirp[i] = std::sin(2 * kPi * (0.5 * t + 0.002 * t * t));
        growing[i] = (1 + 0.01 * t) * std::sin(2 * kPi * t);
        drifting[i] = std::sin(2 * kPi * t) + 0.01 * t;
    }
    const auto c = stationarity_test(chirp, mean_period(chirp), 0.01);
    INFO(c.note);
    CHECK(c.tested);
    CHECK_FALSE(c.stationary);
    CHECK(c.statistic == "RMS frequency");
    CHECK(c.segments == 16);
    CHECK(c.f > 10 * c.threshold);
    CHECK(c.first == Approx(0.525).epsilon(0.1));  // cycles per time unit in the first sixteenth
    CHECK(c.last == Approx(1.275).epsilon(0.1));
    const auto g = stationarity_test(growing, mean_period(growing), 0.01);
    INFO(g.note);
    CHECK_FALSE(g.stationary);
    const auto d = stationarity_test(drifting, mean_period(drifting), 0.01);
    INFO(d.note);
    CHECK_FALSE(d.stationary);
}

TEST_CASE("stationary chaos and noise pass the test", "[classify][stationarity]") {
    using namespace snake::cls::reference;
    for (const auto& x : {lorenz(20000, 0.01), lorenz(50000, 0.02), henon(10000), logistic(4.0, 10000), white(10000, 3),
                          ar1(10000, 0.9, 4), pink(8192, 5)}) {
        const auto s = stationarity_test(x, mean_period(x));
        INFO(s.note);
        CHECK(s.tested);
        CHECK(s.stationary);
        CHECK(s.threshold > 1);
    }
}

TEST_CASE("a record of fewer than 48 mean periods is not tested", "[classify][stationarity]") {
    std::vector<double> x(1000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * kPi * 0.01 * static_cast<double>(i));
    const auto s = stationarity_test(x, mean_period(x));
    CHECK_FALSE(s.tested);
    CHECK(s.stationary);
    CHECK_THAT(s.note, Catch::Contains("not tested: 9.52 mean periods, 48 needed"));
}
