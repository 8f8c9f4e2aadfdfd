// classify/exponents/jacobians.hpp: the spectrum from local maps (a map's state, where it is exact up to
// the fit), the flow's checks (a zero exponent, no dependence on the span), and what the
// classifier takes: Roessler's slow exponent from the local maps where the divergence of
// nearest neighbours is 29 % low; Thomas' flow in 5 delays, whose local maps have no zero
// exponent, left to the divergence; Roessler at 10 samples per period, whose own structure the
// noise estimate reads as noise, measured on the series as given; a noisy Lorenz series, whose
// noise the reduction removes, not given to the local maps at all.
#include "classify/exponents/jacobians.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "classify/model_tests/benettin.hpp"
#include "classify/labels/classify.hpp"
#include "classify/labels/evidence_report.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

using namespace snake::cls;

namespace {

/// Points of the series as an embedding's rows (m columns, the given lag's label).
Embedding states(const std::vector<std::vector<double>>& columns, std::size_t lag) {
    Embedding e;
    e.m = columns.size();
    e.n = columns[0].size();
    e.lag = lag;
    for (std::size_t i = 0; i < e.n; ++i)
        for (const auto& c : columns) e.points.push_back(c[i]);
    return e;
}

std::vector<double> sampled(std::unique_ptr<snake::OdeTwin> twin, double dt, std::size_t n) {
    return snake::sample_observable(*twin, dt, n, {0}, 500)[0];
}

}  // namespace

TEST_CASE("local maps of the Henon map's state give both exponents, and their sum is ln b", "[classify]") {
    auto henon = snake::henon_twin();
    const Embedding e = states(snake::sample_observable(*henon, 1, 20000, {0, 1}, 100), 1);
    const JacobianSpectrum s = jacobian_spectrum(e, 1, 1, 0);
    REQUIRE(s.exponents.size() == 2);
    INFO("exponents " << s.exponents[0] << ", " << s.exponents[1] << " from " << s.maps << " maps");
    CHECK(s.maps == 19999);
    CHECK(s.exponents[0] == Approx(0.4191).epsilon(0.03));  // Benettin (the reference table)
    CHECK(s.exponents[0] + s.exponents[1] == Approx(std::log(0.3)).epsilon(0.02));  // det J = -b everywhere
    CHECK(s.error > 0);
    CHECK(s.error < 0.05);
}

TEST_CASE("a map (lag 1) and fewer than three coordinates are not tried", "[classify]") {
    auto henon = snake::henon_twin();
    const auto xy = snake::sample_observable(*henon, 1, 2000, {0, 1}, 100);
    const JacobianExponent map = flow_jacobian_exponent(states(xy, 1), 1, 0);
    CHECK(map.status == JacobianExponent::Status::not_tried);
    CHECK_FALSE(map.accepted());
    CHECK(map.note.find("lag 1") != std::string::npos);
    const JacobianExponent two = flow_jacobian_exponent(states(xy, 3), 1, 0);
    CHECK(two.status == JacobianExponent::Status::too_few_coordinates);
    CHECK(std::isnan(two.exponent));
}

TEST_CASE("Roessler x, 60 samples per mean period, 20,000 points: the local maps find the zero exponent and the slow one",
          "[classify]") {
    auto twin = snake::rossler_twin(0.01);
    const double benettin = snake::largest_lyapunov(*twin, 500, 1.0, 3000).exponent;  // 0.0695
    const double dt = 5.85 / 60;
    const std::vector<double> x = sampled(snake::rossler_twin(0.01), dt, 20000);
    const Evidence ev = classify_series(x, dt);
    INFO("benettin " << benettin << ", exponent " << ev.exponent << " (" << to_string(ev.exponent_method) << "), divergence "
                     << ev.lyapunov.exponent << "; " << ev.local_maps.note);
    CHECK(ev.label == Label::chaotic);
    REQUIRE(ev.local_maps.accepted());
    CHECK(ev.exponent_method == ExponentMethod::local_maps);
    CHECK(ev.exponent == ev.local_maps.exponent);
    CHECK(std::fabs(ev.exponent / benettin - 1) < 0.10);  // the divergence alone: 29 % low
    CHECK(ev.lyapunov.exponent < 0.85 * benettin);        // (what it was before)
    // the flow's zero exponent, at both spans, and the span's own check
    CHECK(std::fabs(ev.local_maps.at_lag.exponents[1]) < kZeroExponentTolerance * ev.exponent);
    CHECK(std::fabs(ev.local_maps.at_half_lag.exponents[1]) < kZeroExponentTolerance * ev.exponent);
    CHECK(ev.local_maps.at_half_lag.span == ev.local_maps.at_lag.span / 2);
    CHECK(ev.uncertainty > 0);
    CHECK(ev.uncertainty < 0.1 * ev.exponent);
    CHECK(exponent_status(ev).use == ExponentUse::measured);
    // what the reader sees: the method named, the spectrum and the checks
    const std::string json = to_json(ev, "x"), text = to_text(ev, "x");
    CHECK(json.find("\"lyapunov_method\": \"local_maps\"") != std::string::npos);
    CHECK(json.find("\"local_maps\": {\"accepted\": true") != std::string::npos);
    CHECK(text.find("local maps in " + std::to_string(ev.local_maps.dimension) + " delay coordinates") != std::string::npos);
    CHECK(text.find("local maps    accepted: largest") != std::string::npos);
}

TEST_CASE("Thomas' flow in 5 delays: local maps without a zero exponent are not used, the divergence stands", "[classify]") {
    const double dt = 24.69 / 60;
    const std::vector<double> x = sampled(snake::thomas_twin(0.02), dt, 20000);
    const Evidence ev = classify_series(x, dt);
    INFO(ev.local_maps.note << "; dimension " << ev.dimension);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.local_maps.status == JacobianExponent::Status::no_zero_exponent);
    CHECK(ev.local_maps.note.find("no zero exponent") != std::string::npos);
    CHECK(ev.exponent_method == ExponentMethod::divergence);
    CHECK(ev.exponent == ev.lyapunov.exponent);
    // what the unchecked local maps would have said: the largest 50 % or more above Benettin's 0.0405
    CHECK(ev.local_maps.exponent > 1.5 * 0.0405);
}

TEST_CASE("Roessler at 10 samples per period: its own structure read as noise, the series as given passes the checks",
          "[classify]") {
    auto twin = snake::rossler_twin(0.01);
    const double benettin = snake::largest_lyapunov(*twin, 500, 1.0, 3000).exponent;
    const double dt = 5.85 / 10;
    const Evidence ev = classify_series(sampled(snake::rossler_twin(0.01), dt, 20000), dt);
    INFO(ev.noise_method << "; " << ev.local_maps.note);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.noise_method.find("simple nonlinear noise reduction") != std::string::npos);  // "9 %" of the spread
    REQUIRE(ev.local_maps.accepted());
    CHECK(ev.local_maps.as_given);
    CHECK(ev.local_maps.note.find("of the series as given (the noise reduction left") != std::string::npos);
    CHECK(ev.exponent_method == ExponentMethod::local_maps);
    CHECK(std::fabs(ev.exponent / benettin - 1) < 0.10);  // the divergence of the reduced copy: 18 % low
}

TEST_CASE("Lorenz x with 10 % noise: no local maps of a noisy series (seed 4's passed the checks at 43 % high)", "[classify]") {
    std::vector<double> x = reference::lorenz(20000, 0.01);
    double mean = 0, sq = 0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    for (double v : x) sq += (v - mean) * (v - mean);
    const double sd = std::sqrt(sq / static_cast<double>(x.size()));
    std::mt19937 g(4);
    std::normal_distribution<double> n(0, 1);
    for (double& v : x) v += 0.10 * sd * n(g);
    const Evidence ev = classify_series(x, 0.01);
    INFO(ev.noise_method << "; " << ev.local_maps.note << "; exponent " << ev.exponent);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.local_maps.status == JacobianExponent::Status::not_tried);
    CHECK(ev.local_maps.note.find("not tried: measurement noise") != std::string::npos);
    CHECK_FALSE(ev.local_maps.as_given);
    CHECK(ev.exponent_method == ExponentMethod::divergence);
    CHECK(ev.exponent == Approx(0.90).epsilon(0.15));  // the local maps had said 1.285
}

TEST_CASE("Roessler over 25 mean periods (200 samples each): not resolved, although the local maps pass their checks",
          "[classify]") {
    const double dt = 5.85 / 200;
    const Evidence ev = classify_series(sampled(snake::rossler_twin(0.01), dt, 5000), dt);
    INFO(ev.reason << "; " << ev.local_maps.note << "; exponent " << ev.exponent);
    // chaos not shown: too short for the exponent, so the label is undetermined, saying why
    CHECK(ev.label == Label::undetermined);
    CHECK(ev.rule == snake::cls::Rule::unresolved);
    CHECK_THAT(ev.reason, Catch::Contains("25.5 mean periods (at least 50 needed)"));
    CHECK(ev.mean_periods == Approx(25).margin(2));
    CHECK(ev.mean_periods < kMinMeanPeriods);
    const ExponentStatus s = exponent_status(ev);
    CHECK(s.use == ExponentUse::not_resolved);
    CHECK_THAT(s.why, Catch::Contains("mean periods (at least 50 needed)"));
    CHECK(ev.exponent > 1.3 * 0.0695);  // what would have been shown: 40 % high
    CHECK(to_json(ev, "x").find("\"lyapunov\": null") != std::string::npos);
}
