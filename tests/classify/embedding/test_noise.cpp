// Measurement noise: its level from the data (classify/embedding/noise.hpp), and the Lyapunov exponent
// of a noisy series against the exponent of the equations (Benettin, computed here).
#include "classify/model_tests/benettin.hpp"
#include "classify/labels/classify.hpp"
#include "classify/embedding/noise.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace {
using namespace snake::cls;

double standard_deviation(const std::vector<double>& x) {
    double m = 0, s = 0;
    for (double v : x) m += v;
    m /= static_cast<double>(x.size());
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size()));
}

/// x with Gaussian measurement noise of `relative` times its standard deviation.
std::vector<double> with_noise(std::vector<double> x, double relative, unsigned seed) {
    const double sd = standard_deviation(x);
    std::mt19937 g(seed);
    std::normal_distribution<double> n(0, 1);
    for (double& v : x) v += relative * sd * n(g);
    return x;
}

/// The largest exponent of the Lorenz equations (10, 28, 8/3), from a twin system.
double lorenz_reference() {
    static const double value = [] {
        auto lorenz = snake::lorenz_twin();
        snake::BenettinOptions o;
        o.transient = 50;
        o.interval = 0.5;
        o.intervals = 600;
        return snake::largest_lyapunov(*lorenz, o).exponent;
    }();
    return value;
}
}  // namespace

TEST_CASE("the noise level of an oversampled series is estimated from its differences", "[classify][noise]") {
    const std::vector<double> clean = reference::lorenz(20000, 0.01);
    const std::size_t lag = choose_lag(clean);
    REQUIRE(lag > 1);
    CHECK(estimate_noise(clean, lag).estimated);
    CHECK(estimate_noise(clean, lag).relative < 1e-3);
    for (double level : {0.02, 0.05, 0.1}) {
        INFO("noise " << level);
        const NoiseEstimate n = estimate_noise(with_noise(clean, level, 3), lag);
        CHECK(n.estimated);
        CHECK(n.relative == Approx(level).epsilon(0.05));
    }
    // A finely sampled sine with 2 % noise (of its standard deviation).
    const auto sine = with_noise(reference::sampled(20000, 0.01, [](double t) { return std::sin(2 * M_PI * 0.5 * t); }), 0.02, 4);
    CHECK(estimate_noise(sine, choose_lag(sine)).relative == Approx(0.02).epsilon(0.05));
    // Not oversampled (a map, white noise): no level is claimed.
    CHECK_FALSE(estimate_noise(reference::white(5000), choose_lag(reference::white(5000))).estimated);
    CHECK_FALSE(estimate_noise(reference::henon(5000), 1).estimated);
}

TEST_CASE("the noise reduction leaves a clean series and a map alone and says so", "[classify][noise]") {
    const std::vector<double> clean = reference::lorenz(5000, 0.01);
    NoiseReduction r = reduce_noise(clean, choose_lag(clean));
    CHECK(r.passes == 0);
    CHECK(r.series == clean);
    CHECK_THAT(r.method, Catch::Contains("negligible"));
    const std::vector<double> map = reference::henon(5000);
    r = reduce_noise(map, 1);
    CHECK(r.passes == 0);
    CHECK_THAT(r.method, Catch::Contains("not oversampled"));
    const std::vector<double> noisy = with_noise(clean, 0.05, 1);
    r = reduce_noise(noisy, choose_lag(noisy));
    CHECK(r.passes == 3);
    CHECK_THAT(r.method, Catch::Contains("Schreiber"));
    CHECK(r.after.relative < 0.5 * r.before.relative);  // the noise left is less than half
}

TEST_CASE("Lorenz x with 5 and 10 percent measurement noise: the exponent within 10 and 20 percent", "[classify][noise]") {
    const double reference = lorenz_reference();
    INFO("Benettin " << reference);
    REQUIRE(reference == Approx(0.906).epsilon(0.03));
    const std::vector<double> clean = reference::lorenz(20000, 0.01);
    for (const auto& [level, tolerance] : {std::pair{0.05, 0.10}, std::pair{0.10, 0.20}})
        for (unsigned seed : {1u, 2u}) {
            const Evidence ev = classify_series(with_noise(clean, level, seed), 0.01);
            INFO("noise " << level << " seed " << seed << ": " << ev.label << ", " << ev.lyapunov.exponent << " +- "
                          << ev.lyapunov.uncertainty << " (m " << ev.dimension << "), noise " << ev.noise.relative
                          << ", " << ev.noise_method);
            CHECK(ev.label == Label::chaotic);
            CHECK(ev.lyapunov.exponent == Approx(reference).epsilon(tolerance));
            CHECK(ev.noise.relative == Approx(level).epsilon(0.05));
            CHECK_THAT(ev.noise_method, Catch::Contains("Schreiber"));
        }
}

TEST_CASE("of a long noisy series only the first kMaxReduced samples are reduced and measured", "[classify][noise]") {
    std::vector<double> x = snake::cls::reference::lorenz(40000, 0.01);
    std::mt19937 g(4);
    std::normal_distribution<double> e(0, 0.05 * 7.9);  // Lorenz x: standard deviation about 7.9
    for (double& v : x) v += e(g);
    const snake::cls::NoiseReduction r = snake::cls::reduce_noise(x, 18);
    INFO(r.method);
    CHECK(r.passes == 3);
    CHECK(r.series.size() == snake::cls::kMaxReduced);
    CHECK_THAT(r.method, Catch::Contains("on the first 32768 samples"));
    CHECK(r.after.relative < 0.5 * r.before.relative);
}
