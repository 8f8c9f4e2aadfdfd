// Welch spectra, lines and harmonics, entropy, cross-spectral phase.
#include "classify/spectrum.hpp"

#include <catch2/catch.hpp>

#include "classify/reference_series.hpp"

using namespace snake::cls;

TEST_CASE("Welch PSD integrates to the variance and finds a line and its harmonics", "[classify][spectrum]") {
    const double dt = 0.01;
    const auto x = snake::cls::reference::sampled(20000, dt, [](double t) {
        return std::sin(2 * M_PI * 2.0 * t) + 0.3 * std::sin(2 * M_PI * 4.0 * t) + 0.1 * std::sin(2 * M_PI * 6.0 * t);
    });
    const Psd p = welch(x, dt);
    double var = 0;
    for (std::size_t k = 1; k < p.power.size(); ++k) var += p.power[k] * p.df;
    CHECK(var == Approx(0.5 * (1 + 0.09 + 0.01)).epsilon(0.02));
    const SpectralSummary s = summarize(p);
    REQUIRE(s.peaks.size() >= 3);
    CHECK(s.dominant == Approx(2.0).epsilon(0.02));
    CHECK(s.independent == 1);  // 4 and 6 Hz are harmonics of 2 Hz
    CHECK(s.line_share > 0.95);
    CHECK(s.entropy < 0.3);
}

TEST_CASE("white noise has a flat spectrum of high entropy and no lines", "[classify][spectrum]") {
    const SpectralSummary s = summarize(welch(snake::cls::reference::white(20000), 1.0));
    CHECK(s.entropy > 0.95);
    CHECK(s.line_share < 0.05);
}

TEST_CASE("the cross-spectral phase of anti-phase series is pi", "[classify][spectrum]") {
    const double dt = 0.01;
    const auto a = snake::cls::reference::sampled(10000, dt, [](double t) { return std::sin(2 * M_PI * 0.8 * t); });
    const auto b = snake::cls::reference::sampled(10000, dt, [](double t) { return -std::sin(2 * M_PI * 0.8 * t) + 0.01 * std::cos(9 * t); });
    double phase = 0, coh = 0;
    cross_phase(a, b, dt, 0.8, &phase, &coh);
    CHECK(std::fabs(std::fabs(phase) - M_PI) < 0.05);
    CHECK(coh > 0.95);
}
