// Welch spectra, lines and harmonics, entropy, cross-spectral phase.
#include "classify/signal/spectrum.hpp"

#include <catch2/catch.hpp>

#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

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

namespace {

/// sum_i a_i sin(2 pi f_i t + i), t = 0, dt, ..., plus white noise of `noise` x its std.
std::vector<double> sines(std::size_t n, double dt, const std::vector<double>& f, const std::vector<double>& a,
                          double noise) {
    auto x = snake::cls::reference::sampled(n, dt, [&](double t) {
        double v = 0;
        for (std::size_t i = 0; i < f.size(); ++i) v += a[i] * std::sin(2 * M_PI * f[i] * t + static_cast<double>(i));
        return v;
    });
    if (noise > 0) {
        double var = 0;
        for (double v : x) var += v * v;
        const double sd = std::sqrt(var / static_cast<double>(x.size()));
        const auto w = snake::cls::reference::white(n, 7);
        for (std::size_t i = 0; i < n; ++i) x[i] += noise * sd * w[i];
    }
    return x;
}

}  // namespace

TEST_CASE("a ratio near a harmonic is two frequencies and an exact harmonic is one", "[classify][spectrum]") {
    // The ratio of two lines against 2 and 3, from 2 % to 15 % off, with and without noise, at
    // 5,000 to 40,000 points of about 63 per period: near is two independent frequencies,
    // exact stays one (the harmonic test within the refined lines' own uncertainty).
    const double f1 = 1 / (2 * M_PI), dt = 0.1;
    for (std::size_t n : {5000, 10000, 40000})
        for (double noise : {0.0, 0.01, 0.02})
            for (double m : {2.0, 3.0})
                for (double off : {0.0, 0.02, 0.05, 0.1, 0.15, std::sqrt(5.0) / 2 - 1, M_PI / 3 - 1}) {
                    if ((off > 0.11 && m == 2) && off != std::sqrt(5.0) / 2 - 1) continue;
                    const double f2 = m * f1 * (1 + off);
                    const SpectralSummary s = line_spectrum(sines(n, dt, {f1, f2}, {1.0, 0.8}, noise), dt);
                    INFO("n " << n << " noise " << noise << " ratio " << f2 / f1);
                    REQUIRE(s.peaks.size() >= 2);
                    CHECK(s.independent == (off == 0 ? 1 : 2));
                    CHECK(s.peaks[0].freq == Approx(f1).epsilon(1e-4));
                    CHECK(s.peaks[1].freq == Approx(f2).epsilon(1e-4));
                    CHECK(s.peaks[1].uncertainty < 1e-4 * f2);
                }
}

TEST_CASE("three close lines are resolved on the whole series, also where Welch merges two", "[classify][spectrum]") {
    // 0.225 and 0.258 are 1.7 Welch bins apart at dt = 0.05 and 10,000 points (one line there).
    for (std::size_t n : {5000, 10000, 40000})
        for (double noise : {0.0, 0.02}) {
            const double dt = 0.05;
            const SpectralSummary s = line_spectrum(sines(n, dt, {0.159, 0.225, 0.258}, {1, 1, 1}, noise), dt);
            INFO("n " << n << " noise " << noise);
            REQUIRE(s.peaks.size() >= 3);
            CHECK(s.independent == 3);
            std::vector<double> f;
            for (std::size_t i = 0; i < 3; ++i) f.push_back(s.peaks[i].freq);
            std::sort(f.begin(), f.end());
            CHECK(f[0] == Approx(0.159).epsilon(1e-3));
            CHECK(f[1] == Approx(0.225).epsilon(1e-3));
            CHECK(f[2] == Approx(0.258).epsilon(1e-3));
        }
}

TEST_CASE("a harmonic series stays one fundamental at full resolution", "[classify][spectrum]") {
    const double dt = 0.01;
    for (double noise : {0.0, 0.02}) {
        const SpectralSummary s = line_spectrum(sines(20000, dt, {2, 4, 6, 8}, {1, 0.5, 0.3, 0.1}, noise), dt);
        CHECK(s.independent == 1);
        CHECK(s.broad == 0);
        for (const Peak& p : s.peaks) CHECK(p.freq == Approx(2.0 * std::round(p.freq / 2)).epsilon(1e-5));
    }
}

TEST_CASE("the interpolation's bias is below its stated floor", "[classify][spectrum]") {
    // Frequencies between the periodogram's samples: the refined line within 0.002 resolution
    // bins of the truth (the uncertainty's floor is 0.01 bin).
    const std::size_t n = 8192;
    const double dt = 1.0, bin = 1.0 / (n * dt);
    for (double frac : {0.0, 0.1, 0.25, 0.37, 0.5}) {
        const double f = (600 + frac) * bin;
        const SpectralSummary s = line_spectrum(sines(n, dt, {f}, {1}, 0), dt);
        REQUIRE(!s.peaks.empty());
        CHECK(std::fabs(s.peaks[0].freq - f) < 0.002 * bin);
    }
}

TEST_CASE("the main line of narrow-band chaos is no harmonic of a broad line below it", "[classify][spectrum]") {
    // Roessler x (phase-coherent chaos): its band at 0.17 was marked the third harmonic of a
    // broad hump at 0.062 (6 % off a third) within Welch's coarse tolerance.
    for (const auto& [dt, n] : {std::pair{0.0976, std::size_t{20000}}, std::pair{0.0195, std::size_t{100000}}}) {
        auto r = snake::rossler_twin(0.01);
        const auto x = snake::sample_observable(*r, dt, n, {0}, 500)[0];
        const SpectralSummary s = line_spectrum(x, dt);
        INFO("dt " << dt << " n " << n);
        REQUIRE(!s.peaks.empty());
        CHECK(s.peaks[0].freq == Approx(0.174).epsilon(0.02));
        CHECK(s.peaks[0].harmonic_of == -1);
        for (const Peak& p : s.peaks)
            if (p.harmonic_of >= 0) CHECK(p.broad == s.peaks[static_cast<std::size_t>(p.harmonic_of)].broad);
    }
}

TEST_CASE("the share of power in lines is a share: at most 1 for lines at the lowest bins", "[spectrum]") {
    // two sines whose slower line falls on Welch bin 2: its window reached bin 0 (the mean,
    // left out of the total), and the share was 1.12 (issue 47)
    for (const auto& [n, dt, f2] : {std::tuple{4000, 0.01, 0.37}, std::tuple{2000, 0.01, 1.618}, std::tuple{1000, 0.01, 3.7},
                                    std::tuple{4000, 0.01, 0.618}}) {
        std::vector<double> x(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = std::sin(2 * M_PI * i * dt) + std::sin(2 * M_PI * f2 * i * dt);
        const snake::cls::SpectralSummary s = snake::cls::line_spectrum(x, dt);
        INFO("n " << n << ", f2 " << f2);
        CHECK(s.line_share <= 1.0);
        CHECK(s.line_share > 0.9);
        CHECK(s.sharp_share <= s.line_share * (1 + 1e-12));
    }
}
