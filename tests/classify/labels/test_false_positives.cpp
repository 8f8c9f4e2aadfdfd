// The false-positive suite: series of many kinds that are not chaotic, none of which may be
// labelled chaotic (each may be periodic, quasiperiodic, fixedpoint, noise or undetermined),
// and the chaotic references, which must stay chaotic, at any scale and offset.
#include "classify/labels/classify.hpp"
#include "classify/labels/multivariate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "classify/testing/reference_series.hpp"

using snake::cls::classify_series;
using snake::cls::Label;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Case {
    std::string name;
    std::vector<double> x;
    double dt;
};

std::vector<double> of(std::size_t n, double dt, const std::function<double(double)>& f) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = f(static_cast<double>(i) * dt);
    return x;
}

/// x' = f(x) by RK4 at step h, sampled every `every` steps after `skip` steps; coordinate 0.
std::vector<double> flow(const std::function<std::vector<double>(const std::vector<double>&, double)>& f, std::vector<double> s,
                         double h, std::size_t n, std::size_t every, std::size_t skip) {
    std::vector<double> out;
    double t = 0;
    const auto axpy = [](const std::vector<double>& a, const std::vector<double>& b, double c) {
        std::vector<double> r(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] + c * b[i];
        return r;
    };
    for (std::size_t step = 0; out.size() < n; ++step) {
        if (step >= skip && (step - skip) % every == 0) out.push_back(s[0]);
        const auto k1 = f(s, t), k2 = f(axpy(s, k1, h / 2), t + h / 2), k3 = f(axpy(s, k2, h / 2), t + h / 2),
                   k4 = f(axpy(s, k3, h), t + h);
        for (std::size_t i = 0; i < s.size(); ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        t += h;
    }
    return out;
}

std::vector<double> map_orbit(double r, std::size_t n, double noise = 0, unsigned seed = 1) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> e(0, 1);
    std::vector<double> x(n);
    double v = 0.3;
    for (int i = 0; i < 2000; ++i) v = r * v * (1 - v);
    for (std::size_t i = 0; i < n; ++i) {
        v = r * v * (1 - v);
        x[i] = v + noise * e(g);
    }
    return x;
}

std::vector<double> random_walk(std::size_t n, unsigned seed) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> e(0, 1);
    std::vector<double> x(n);
    double v = 0;
    for (double& u : x) u = v += e(g);
    return x;
}

std::vector<double> random_sines(std::size_t n, double dt, int count, unsigned seed) {
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> f(0.05, 2.0), p(0, 2 * kPi);
    std::vector<double> freq(count), phase(count);
    for (int i = 0; i < count; ++i) freq[i] = f(g), phase[i] = p(g);
    return of(n, dt, [&](double t) {
        double s = 0;
        for (int i = 0; i < count; ++i) s += std::sin(2 * kPi * freq[i] * t + phase[i]);
        return s;
    });
}

std::vector<double> ar2(std::size_t n, unsigned seed) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> e(0, 1);
    std::vector<double> x(n, 0.0);
    for (std::size_t i = 2; i < n; ++i) x[i] = 1.8 * x[i - 1] - 0.9 * x[i - 2] + e(g);
    return x;
}

std::vector<Case> non_chaotic() {
    const double golden = (1 + std::sqrt(5.0)) / 2;
    using snake::cls::reference::ar1;
    using snake::cls::reference::pink;
    using snake::cls::reference::white;
    std::vector<Case> c;
    // short periodic and quasiperiodic records (the issue's: 10 periods of two sines; 200 samples of a sine)
    c.push_back({"two sines, golden ratio, 1000 samples (10 periods)", of(1000, 0.01, [&](double t) {
                     return std::sin(2 * kPi * t) + std::sin(2 * kPi * golden * t);
                 }), 0.01});
    c.push_back({"two sines, golden ratio, 500 samples", of(500, 0.02, [&](double t) {
                     return std::sin(2 * kPi * t) + std::sin(2 * kPi * golden * t);
                 }), 0.02});
    for (double per_period : {5.0, 8.0, 12.5, 20.0, 40.0})
        c.push_back({"sine, 200 samples, " + std::to_string(per_period) + " per period",
                     of(200, 1.0 / per_period, [](double t) { return std::sin(2 * kPi * t + 0.3); }), 1.0 / per_period});
    c.push_back({"three incommensurate sines, 3000 samples", of(3000, 0.05, [&](double t) {
                     return std::sin(2 * kPi * t) + 0.7 * std::sin(2 * kPi * golden * t) + 0.5 * std::sin(2 * kPi * std::sqrt(3.0) * t);
                 }), 0.05});
    c.push_back({"sawtooth", of(5000, 0.01, [](double t) { return t - std::floor(t); }), 0.01});
    c.push_back({"square wave", of(5000, 0.013, [](double t) { return std::sin(2 * kPi * t) >= 0 ? 1.0 : -1.0; }), 0.013});
    c.push_back({"triangle wave", of(5000, 0.01, [](double t) { return std::fabs(2 * (t - std::floor(t + 0.5))); }), 0.01});
    // chirps and drifting frequencies
    c.push_back({"linear chirp sin(2 pi (0.5 t + 0.002 t^2)), 20,000 samples",
                 of(20000, 0.01, [](double t) { return std::sin(2 * kPi * (0.5 * t + 0.002 * t * t)); }), 0.01});
    c.push_back({"linear chirp, 5000 samples", of(5000, 0.02, [](double t) { return std::sin(2 * kPi * (0.3 * t + 0.005 * t * t)); }),
                 0.02});
    c.push_back({"exponential chirp", of(10000, 0.01, [](double t) { return std::sin(2 * kPi * 10 * (std::exp(0.01 * t) - 1)); }), 0.01});
    c.push_back({"frequency drifting over the record", of(10000, 0.01, [](double t) {
                     return std::sin(2 * kPi * (t + 8 * std::sin(2 * kPi * t / 100)));
                 }), 0.01});
    c.push_back({"chirp with noise", [] {
                     auto x = of(10000, 0.01, [](double t) { return std::sin(2 * kPi * (0.5 * t + 0.003 * t * t)); });
                     const auto n = white(10000, 9);
                     for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.05 * n[i];
                     return x;
                 }(), 0.01});
    // damped and growing oscillations
    c.push_back({"damped oscillation", of(10000, 0.01, [](double t) { return std::exp(-0.05 * t) * std::sin(2 * kPi * t); }), 0.01});
    c.push_back({"weakly damped oscillation (to a tenth)", of(10000, 0.01, [](double t) {
                     return std::exp(-0.023 * t) * std::sin(2 * kPi * t);
                 }), 0.01});
    c.push_back({"growing oscillation", of(10000, 0.01, [](double t) { return std::exp(0.01 * t) * std::sin(2 * kPi * t); }), 0.01});
    // relaxation cycles: van der Pol
    for (double mu : {1.0, 5.0})
        c.push_back({"van der Pol mu = " + std::to_string(mu),
                     flow([mu](const std::vector<double>& s, double) { return std::vector<double>{s[1], mu * (1 - s[0] * s[0]) * s[1] - s[0]}; },
                          {2, 0}, 0.005, 8000, 4, 20000),
                     0.02});
    c.push_back({"forced van der Pol, quasiperiodic",
                 flow([golden](const std::vector<double>& s, double t) {
                     return std::vector<double>{s[1], 1.0 * (1 - s[0] * s[0]) * s[1] - s[0] + 0.5 * std::cos(golden * t)};
                 }, {2, 0}, 0.01, 10000, 10, 5000),
                 0.1});
    // modulated sines
    c.push_back({"amplitude-modulated sine", of(10000, 0.01, [](double t) {
                     return (1 + 0.5 * std::sin(2 * kPi * 0.05 * t)) * std::sin(2 * kPi * t);
                 }), 0.01});
    c.push_back({"frequency-modulated sine", of(10000, 0.01, [](double t) {
                     return std::sin(2 * kPi * t + 3 * std::sin(2 * kPi * 0.07 * t));
                 }), 0.01});
    c.push_back({"sine plus 5 % noise", [] {
                     auto x = of(5000, 0.02, [](double t) { return std::sin(2 * kPi * t); });
                     const auto n = white(5000, 4);
                     for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.05 * n[i];
                     return x;
                 }(), 0.02});
    // periodic windows of maps
    for (double r : {3.2, 3.5, 3.74, 3.83, 3.845}) c.push_back({"logistic map in a periodic window, r = " + std::to_string(r), map_orbit(r, 5000), 1});
    c.push_back({"logistic period 3 with small noise", map_orbit(3.83, 5000, 1e-3, 5), 1});
    c.push_back({"circle map, quasiperiodic (K = 0.5)", [&] {
                     std::vector<double> x(5000);
                     double th = 0.1;
                     for (double& v : x) {
                         th = th + (golden - 1) - 0.5 / (2 * kPi) * std::sin(2 * kPi * th);
                         v = std::sin(2 * kPi * th);
                     }
                     return x;
                 }(), 1});
    // noise: white, red, 1/f, brown, an AR(2) oscillator, a sum of random-phase sines
    c.push_back({"white noise", white(5000, 11), 1});
    c.push_back({"red noise AR(1) 0.9", ar1(5000, 0.9, 12), 1});
    c.push_back({"red noise AR(1) 0.99", ar1(10000, 0.99, 13), 1});
    c.push_back({"1/f noise", pink(8192, 14), 1});
    c.push_back({"brown noise (random walk)", random_walk(5000, 15), 1});
    c.push_back({"noisy oscillator AR(2)", ar2(8000, 16), 1});
    c.push_back({"50 random-phase sines", random_sines(10000, 0.05, 50, 17), 0.05});
    c.push_back({"200 random-phase sines", random_sines(10000, 0.05, 200, 18), 0.05});
    // a periodic signal with rare jumps of its level
    c.push_back({"sine with rare jumps", [] {
                     auto x = of(10000, 0.01, [](double t) { return std::sin(2 * kPi * t); });
                     for (std::size_t i = 0; i < x.size(); ++i) x[i] += (i > 2500) + (i > 6100) * -2.0 + (i > 8300) * 1.5;
                     return x;
                 }(), 0.01});
    c.push_back({"sine with rare phase jumps", [] {
                     std::vector<double> x(10000);
                     double phase = 0;
                     for (std::size_t i = 0; i < x.size(); ++i) {
                         if (i == 3000 || i == 7000) phase += 2.0;
                         x[i] = std::sin(2 * kPi * 0.01 * static_cast<double>(i) * 1.0 + phase);
                     }
                     return x;
                 }(), 0.01});
    return c;
}

std::vector<double> scaled(const std::vector<double>& x, double scale, double offset) {
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = scale * (x[i] + offset);
    return y;
}

}  // namespace

TEST_CASE("the false-positive suite: no series that is not chaotic is labelled chaotic", "[classify][false_positives]") {
    const std::vector<Case> cases = non_chaotic();
    CHECK(cases.size() >= 40);
    int fixedpoint = 0, regular = 0, noise = 0, undetermined = 0;
    for (const Case& c : cases) {
        const auto ev = classify_series(c.x, c.dt);
        INFO(c.name << ": " << to_string(ev.label) << " because " << ev.reason);
        CHECK(ev.label != Label::chaotic);
        fixedpoint += ev.label == Label::fixedpoint;
        regular += ev.label == Label::periodic || ev.label == Label::quasiperiodic;
        noise += ev.label == Label::noise;
        undetermined += ev.label == Label::undetermined;
    }
    // most are told for what they are, not only "undetermined"
    CHECK(fixedpoint + regular + noise >= static_cast<int>(cases.size()) / 2);
}

TEST_CASE("the false-positive suite in two columns: no series with its delayed copy is labelled chaotic", "[classify][false_positives][slow]") {
    // each series and its copy a few samples later (one for a map) as two columns of one
    // system, through the multivariate path (its model, its mixed embedding): found this way,
    // the logistic map's period-5 window and a sine with rare phase jumps were chaotic
    for (const Case& c : non_chaotic()) {
        const std::vector<std::size_t> delays = c.dt == 1 ? std::vector<std::size_t>{1} : std::vector<std::size_t>{2, 7};
        for (std::size_t d : delays) {
            if (c.x.size() < 200 + d) continue;  // the multivariate path needs 200 points
            const auto m = snake::cls::classify_multivariate(
                {std::vector<double>(c.x.begin(), c.x.end() - static_cast<long>(d)), std::vector<double>(c.x.begin() + static_cast<long>(d), c.x.end())},
                c.dt);
            INFO(c.name << ", copy " << d << " samples later: " << to_string(m.label) << " because " << m.reason);
            CHECK(m.label != Label::chaotic);
        }
    }
}

TEST_CASE("the issue's examples: undetermined or regular, with the reason", "[classify][false_positives]") {
    const double golden = (1 + std::sqrt(5.0)) / 2;
    const auto torus = classify_series(of(1000, 0.01, [&](double t) { return std::sin(2 * kPi * t) + std::sin(2 * kPi * golden * t); }), 0.01);
    INFO(torus.reason);
    CHECK(torus.label != Label::chaotic);
    if (torus.label == Label::undetermined) CHECK_THAT(torus.reason, Catch::Contains("mean periods (at least 50 needed)"));
    const auto chirp = classify_series(of(20000, 0.01, [](double t) { return std::sin(2 * kPi * (0.5 * t + 0.002 * t * t)); }), 0.01);
    INFO(chirp.reason);
    CHECK(chirp.label == Label::undetermined);
    CHECK(chirp.rule == snake::cls::Rule::non_stationary);
    CHECK_THAT(chirp.reason, Catch::Contains("not stationary") && Catch::Contains("RMS frequency"));
    CHECK(chirp.stationarity.tested);
    CHECK(chirp.stationarity.first == Approx(0.5 + 0.004 * 12.5 / 2).epsilon(0.15));  // the first segment's frequency, cycles per time unit
    // a clean sine of 3 and of 15 periods: its lines not resolved yet, and no better predicted
    // than its surrogates, but predictable: not noise (both were "noise" before)
    for (std::size_t n : {300, 1500}) {
        const auto sine = classify_series(of(n, 0.01, [](double t) { return std::sin(2 * kPi * t); }), 0.01);
        INFO(n << " samples: " << to_string(sine.label) << " because " << sine.reason);
        CHECK(sine.label == Label::undetermined);
        CHECK(sine.rule == snake::cls::Rule::smooth);
        CHECK_THAT(sine.reason, Catch::Contains("not noise") && Catch::Contains("mean periods"));
    }
}

TEST_CASE("a smooth record too short for the surrogate test is not called noise and rough short noise still is", "[classify][false_positives]") {
    // 3 periods of two incommensurate sines: 62 % of the variance unpredicted, as much as its
    // surrogates' (too few recurrences), but smooth: undetermined (was "noise"), in one column
    // and in two (two phase-shifted sines, predicted to 0.1 %: was "noise" in two columns)
    const auto two = [](double t) { return std::sin(2 * kPi * t) + std::sin(2 * kPi * 1.618034 * t); };
    const auto one = classify_series(of(300, 0.01, two), 0.01);
    INFO(to_string(one.label) << " because " << one.reason);
    CHECK(one.label == Label::undetermined);
    CHECK(one.rule == snake::cls::Rule::smooth);
    CHECK_THAT(one.reason, Catch::Contains("not shown to be noise") && Catch::Contains("too few recurrences"));
    using Pair = std::pair<std::function<double(double)>, std::function<double(double)>>;
    for (const Pair& p : {Pair{two, [](double t) { return std::cos(2 * kPi * t); }},
                          Pair{[](double t) { return std::sin(2 * kPi * t); }, [](double t) { return std::sin(2 * kPi * t + 1); }}}) {
        const snake::cls::MultivariateEvidence m = snake::cls::classify_multivariate({of(300, 0.01, p.first), of(300, 0.01, p.second)}, 0.01);
        INFO("two columns: " << to_string(m.label) << " because " << m.reason);
        CHECK(m.label == Label::undetermined);
        CHECK(m.rule == snake::cls::Rule::smooth);
    }
    // AR(1) noise as short (300 samples): rough, still noise
    const auto ar = classify_series(snake::cls::reference::ar1(300, 0.9, 3), 1);
    INFO("AR(1): " << ar.reason);
    CHECK(ar.label == Label::noise);
}

TEST_CASE("a sine with rare phase jumps and its delayed copy are not chaotic in two columns", "[classify][false_positives]") {
    // the states lie on an ellipse but for the rows across the jumps: the model's Jacobians
    // across it are not determined by the data and gave a resolved exponent of 150 per time
    // unit ("chaotic"); now the tangent vector is kept on the ellipse
    std::vector<double> x(10000);
    double phase = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (i == 3000 || i == 7000) phase += 2.0;
        x[i] = std::sin(2 * kPi * 0.01 * static_cast<double>(i) + phase);
    }
    for (std::size_t delay : {2, 7}) {
        const snake::cls::MultivariateEvidence m = snake::cls::classify_multivariate(
            {std::vector<double>(x.begin(), x.end() - static_cast<long>(delay)), std::vector<double>(x.begin() + static_cast<long>(delay), x.end())},
            0.01);
        INFO("delay " << delay << ": " << to_string(m.label) << " because " << m.reason);
        CHECK(m.label != Label::chaotic);
    }
}

TEST_CASE("periodic windows of a map in two delays are periodic, not chaotic", "[classify][false_positives]") {
    // two columns (x_n, x_n+1): the model of the next state was fitted to the orbit's few points
    // and its Jacobians gave a resolved positive exponent (r = 3.74 was "chaotic", the others
    // "undetermined")
    for (double r : {3.2, 3.5, 3.74, 3.83, 3.845}) {
        const std::vector<double> x = map_orbit(r, 5001);
        const snake::cls::MultivariateEvidence m = snake::cls::classify_multivariate(
            {std::vector<double>(x.begin(), x.end() - 1), std::vector<double>(x.begin() + 1, x.end())}, 1);
        INFO("r = " << r << ": " << to_string(m.label) << " because " << m.reason);
        CHECK(m.label == Label::periodic);
    }
}

TEST_CASE("labels do not depend on the series' scale and offset (1e-200 .. 1e200)", "[classify][false_positives]") {
    using snake::cls::reference::henon;
    using snake::cls::reference::lorenz;
    const std::vector<Case> cases = {
        {"Lorenz x", lorenz(20000, 0.01), 0.01},
        {"Henon", henon(5000), 1},
        // the suite's shorter chirp (the 20,000 samples cost 1 s a classification; the
        // issue's examples test has that one)
        {"linear chirp", of(5000, 0.02, [](double t) { return std::sin(2 * kPi * (0.3 * t + 0.005 * t * t)); }), 0.02},
        {"two sines, 10 periods", of(1000, 0.01, [](double t) { return std::sin(2 * kPi * t) + std::sin(2 * kPi * 1.618034 * t); }),
         0.01},
        {"red noise", snake::cls::reference::ar1(5000, 0.9, 12), 1},
    };
    for (const Case& c : cases) {
        const auto base = classify_series(c.x, c.dt);
        for (double scale : {1e-200, 1e-7, 3.7, 1e200}) {
            for (double offset : {0.0, 40.0}) {
                const auto ev = classify_series(scaled(c.x, scale, offset), c.dt);
                INFO(c.name << " x " << scale << " + " << offset << ": " << to_string(ev.label) << " (" << ev.reason << ") against "
                            << to_string(base.label));
                CHECK(ev.label == base.label);
                CHECK(ev.rule == base.rule);
            }
        }
        if (c.name == "Lorenz x" || c.name == "Henon") CHECK(base.label == Label::chaotic);  // the chaotic references stay chaotic
    }
}
