// The classifier on every reference series, as a markdown table (docs/classify.md):
//   build/bench/classify_references [--skip-slow]
// Each series is generated here from its equations; each reference exponent is Benettin's
// method on the same equations (classify/model_tests/benettin.hpp), computed here too, never copied. A row
// is "ok" when the label is the expected one and, for chaos, the exponent is within 15 % of
// the reference. About 6 minutes on one core (--skip-slow: without the 20,000-point Lorenz-96
// N = 40 rows, about 4 minutes).
#include "classify/model_tests/benettin.hpp"
#include "classify/labels/classify.hpp"
#include "classify/labels/multivariate.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>

namespace {
using namespace snake::cls;
using Clock = std::chrono::steady_clock;

struct Outcome {
    std::string label, method;
    double exponent = std::nan("");
    std::string unresolved;  ///< chaotic, but the divergence did not resolve an exponent: why, in short
};

template <class Ev>
Outcome outcome(const Ev& e) {
    const ExponentUse use = exponent_status(e).use;
    Outcome o{to_string(e.label), to_string(e.exponent_method), use == ExponentUse::measured ? e.exponent : std::nan(""), {}};
    if (use == ExponentUse::not_resolved) {
        const LyapunovResult& l = e.lyapunov;
        char b[96];
        if (l.range < kMinDivergenceRange) std::snprintf(b, sizeof b, "not resolved (neighbours %.2gx closer)", std::exp(l.range));
        else std::snprintf(b, sizeof b, "not resolved (%.3g at m = %zu, %.3g at m = %zu)", l.exponent, l.dimension, l.check_exponent, l.check_dimension);
        o.unresolved = b;
    }
    return o;
}
Outcome scalar(const std::vector<double>& x, double dt) { return outcome(classify_series(x, dt)); }
Outcome several(const Columns& x, double dt) { return outcome(classify_multivariate(x, dt)); }

double benettin(snake::TwinSystem& s, double transient, double interval, int intervals) {
    return snake::largest_lyapunov(s, transient, interval, intervals).exponent;
}

std::vector<double> with_noise(std::vector<double> x, double level, unsigned seed) {
    double mean = 0, var = 0;
    for (double v : x) mean += v / static_cast<double>(x.size());
    for (double v : x) var += (v - mean) * (v - mean) / static_cast<double>(x.size());
    std::mt19937 g(seed);
    std::normal_distribution<double> e(0, level * std::sqrt(var));
    for (double& v : x) v += e(g);
    return x;
}

std::vector<int> first(int n) {
    std::vector<int> c;
    for (int i = 0; i < n; ++i) c.push_back(i);
    return c;
}

int failures = 0;

void row(const char* series, const char* observed, std::size_t points, const char* expected, double reference,
         const std::function<Outcome()>& run) {
    const auto t0 = Clock::now();
    const Outcome o = run();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    char exponent[96] = "-", ref[32] = "-", error[32] = "-";
    if (std::isfinite(o.exponent)) std::snprintf(exponent, sizeof exponent, "%.4g (%s)", o.exponent, o.method.c_str());
    if (!o.unresolved.empty()) std::snprintf(exponent, sizeof exponent, "%s", o.unresolved.c_str());
    if (std::isfinite(reference)) std::snprintf(ref, sizeof ref, "%.4g", reference);
    bool ok = o.label == expected;
    if (std::isfinite(reference) && std::isfinite(o.exponent)) {
        const double err = (o.exponent - reference) / reference;
        std::snprintf(error, sizeof error, "%+.1f %%", 100 * err);
        ok = ok && std::fabs(err) <= 0.15;
    } else if (std::isfinite(reference)) {
        ok = false;  // chaos expected, no exponent shown
    }
    if (!ok) ++failures;
    std::printf("| %s | %s | %zu | %s | %s | %s | %s | %s | %s | %.1f |\n", series, observed, points, expected, o.label.c_str(),
                exponent, ref, error, ok ? "ok" : "**no**", seconds);
    std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
    const bool skip_slow = argc > 1 && std::strcmp(argv[1], "--skip-slow") == 0;
    namespace ref = snake::cls::reference;
    std::printf("| series | observed | points | expected | label | exponent (method) | Benettin | error | ok | s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");

    row("logistic r = 4", "x", 10000, "chaotic", std::log(2.0), [] { return scalar(ref::logistic(4.0, 10000), 1); });
    row("logistic r = 3.5", "x", 10000, "periodic", NAN, [] { return scalar(ref::logistic(3.5, 10000), 1); });
    {
        auto h = snake::henon_twin();
        const double want = benettin(*h, 100, 1, 20000);
        row("Henon (1.4, 0.3)", "x", 10000, "chaotic", want, [] { return scalar(ref::henon(10000), 1); });
    }
    {
        auto l = snake::lorenz_twin();
        const double want = benettin(*l, 50, 0.5, 1000);
        row("Lorenz, dt 0.01", "x", 20000, "chaotic", want, [] { return scalar(ref::lorenz(20000, 0.01), 0.01); });
        row("Lorenz, dt 0.01", "x + 5 % noise", 20000, "chaotic", want,
            [] { return scalar(with_noise(ref::lorenz(20000, 0.01), 0.05, 1), 0.01); });
        row("Lorenz, dt 0.01", "x + 10 % noise", 20000, "chaotic", want,
            [] { return scalar(with_noise(ref::lorenz(20000, 0.01), 0.10, 1), 0.01); });
        row("Lorenz, dt 0.01", "x, y, z", 20000, "chaotic", want, [] {
            auto s = snake::lorenz_twin(0.001);
            return several(snake::sample_observable(*s, 0.01, 20000, {}, 50), 0.01);
        });
    }
    for (double tau : {17.0, 30.0}) {
        auto mg = snake::mackey_glass_twin(tau);
        const double want = benettin(*mg, 1000, 10, 3000);
        const std::string name = "Mackey-Glass tau = " + std::to_string(static_cast<int>(tau)) + ", every 1";
        row(name.c_str(), "x(t)", 20000, "chaotic", want, [tau] {
            auto run = snake::mackey_glass_twin(tau);
            return scalar(snake::sample_observable(*run, 1.0, 20000, {run->dimension() - 1}, 500)[0], 1);  // x(t)
        });
    }
    for (int n : {10, 40}) {
        auto l = snake::lorenz96_twin(n);
        const double want = benettin(*l, 20, 0.2, 1500);
        const std::string name = "Lorenz-96 N = " + std::to_string(n) + ", F = 8, dt 0.05";
        const auto sample = [n](std::size_t points, const std::vector<int>& coords) {
            auto s = snake::lorenz96_twin(n);
            return snake::sample_observable(*s, 0.05, points, coords, 50);
        };
        row(name.c_str(), "x_0", 20000, "chaotic", want, [&] { return scalar(sample(20000, {0})[0], 0.05); });
        row(name.c_str(), "3 coordinates", 20000, "chaotic", want, [&] { return several(sample(20000, {0, n / 3, 2 * n / 3}), 0.05); });
        if (n == 40) row(name.c_str(), "10 coordinates", 8000, "chaotic", want, [&] { return several(sample(8000, first(10)), 0.05); });
        row(name.c_str(), "every coordinate", 4000, "chaotic", want, [&] { return several(sample(4000, first(n)), 0.05); });
        if (n == 10 || !skip_slow)
            row(name.c_str(), "every coordinate", 20000, "chaotic", want, [&] { return several(sample(20000, first(n)), 0.05); });
    }
    for (double eps : {0.1, 0.3}) {
        auto c = snake::coupled_map_lattice_twin(10, eps);
        const double want = benettin(*c, 1000, 1, 20000);
        const std::string name = "logistic lattice, 10 sites, eps = " + std::to_string(eps).substr(0, 3);
        const auto sample = [eps](const std::vector<int>& coords) {
            auto s = snake::coupled_map_lattice_twin(10, eps);
            return snake::sample_observable(*s, 1, 8000, coords, 1000);
        };
        row(name.c_str(), "site 0", 8000, "chaotic", want, [&] { return scalar(sample({0})[0], 1); });
        row(name.c_str(), "every site", 8000, "chaotic", want, [&] { return several(sample(first(10)), 1); });
    }
    const double dt = 0.01;
    row("sine", "x", 10000, "periodic", NAN,
        [] { return scalar(ref::sampled(10000, 0.01, [](double t) { return std::sin(2 * M_PI * 1.3 * t); }), 0.01); });
    row("two incommensurate sines", "x", 10000, "quasiperiodic", NAN, [dt] {
        return scalar(ref::sampled(10000, dt, [](double t) { return std::sin(2 * M_PI * t) + 0.7 * std::sin(2 * M_PI * std::sqrt(2.0) * t); }), dt);
    });
    row("damped oscillation", "x", 10000, "fixedpoint", NAN, [dt] {
        return scalar(ref::sampled(10000, dt, [](double t) { return std::exp(-t) * std::cos(2 * M_PI * t); }), dt);
    });
    row("white noise", "x", 10000, "noise", NAN, [] { return scalar(ref::white(10000), 1); });
    row("red noise, AR(1) 0.9", "x", 10000, "noise", NAN, [] { return scalar(ref::ar1(10000, 0.9), 1); });
    row("1/f noise", "x", 10000, "noise", NAN, [] { return scalar(ref::pink(10000), 1); });
    row("red noise cubed", "x^3", 10000, "noise", NAN, [] {
        auto x = ref::ar1(10000, 0.95, 5);
        for (double& v : x) v = v * v * v;
        return scalar(x, 1);
    });
    row("3 cross-coupled AR(1), cubed", "3 columns", 8000, "noise", NAN, [] {
        std::mt19937 g(1);
        std::normal_distribution<double> e(0, 1);
        Columns x(3, std::vector<double>(8000));
        double a = 0, b = 0, c = 0;
        for (std::size_t i = 0; i < 8000; ++i) {
            const double common = e(g);
            a = 0.95 * a + common;
            b = 0.9 * b + 0.5 * common + e(g);
            c = 0.8 * c + 0.3 * a + e(g);
            x[0][i] = a * a * a;
            x[1][i] = b * b * b;
            x[2][i] = c * c * c;
        }
        return several(x, 1);
    });
    std::printf("\n%d row(s) not ok\n", failures);
    return 0;
}
