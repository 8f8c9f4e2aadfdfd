// Classifier benchmark, one core: time and peak memory (each case in its own process, its
// maximum resident set) of
//   - the largest Lyapunov exponent and the full classification of Lorenz x(t) (dt = 0.01)
//     for 1e4, 1e5 and 1e6 points, and with 5 % measurement noise (estimate and reduction);
//   - several observables at once: Lorenz-96 N = 10 in 3 and in 10 coordinates (2e4 points),
//     N = 40 in all 40 (4e3 and 2e4 points: the global model's case);
//   - a robot run: the 5-car train (a = 1, k = 5, the paper's irregular mode) for 300 s at
//     100 Hz, its 10 wheel speeds together and one wheel alone.
//   bench_classify [--skip-slow]   (--skip-slow: without the 1e6-point classification)
#include "classify/labels/classify.hpp"
#include "classify/labels/multivariate.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {
using namespace snake::cls;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Runs `work` in a child process (its result line on stdout) and prints the child's peak
/// resident memory: every case is measured from a fresh process.
void measure(const std::function<void()>& work) {
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        work();
        std::fflush(stdout);
        _exit(0);
    }
    int status = 0;
    rusage use{};
    wait4(pid, &status, 0, &use);
    std::printf("        peak memory %.1f MB%s\n", static_cast<double>(use.ru_maxrss) / 1024.0,
                WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : " (the case failed)");
}

std::vector<double> with_noise(std::vector<double> x, double level) {
    double mean = 0, var = 0;
    for (double v : x) mean += v / static_cast<double>(x.size());
    for (double v : x) var += (v - mean) * (v - mean) / static_cast<double>(x.size());
    std::mt19937 g(1);
    std::normal_distribution<double> e(0, level * std::sqrt(var));
    for (double& v : x) v += e(g);
    return x;
}

/// "exponent 0.9084 (divergence)", or why none is shown ("exponent n/a: not resolved: ...")
template <class Ev>
std::string exponent_text(const Ev& ev) {
    const std::string na = lyapunov_not_applicable(ev);
    if (!na.empty()) return "exponent n/a (" + na.substr(0, na.find(';')) + ")";
    char b[64];
    std::snprintf(b, sizeof b, "exponent %.4g (%s)", ev.exponent, to_string(ev.exponent_method));
    return b;
}

void multivariate_case(const char* name, const Columns& cols, double dt) {
    const auto t0 = std::chrono::steady_clock::now();
    const MultivariateEvidence ev = classify_multivariate(cols, dt);
    std::printf("%s: %s, %s, %zu embedding coordinates, in %.2f s\n", name, to_string(ev.label), exponent_text(ev).c_str(),
                ev.lyapunov.dimension, seconds_since(t0));
}
}  // namespace

int main(int argc, char** argv) {
    const bool skip_slow = argc > 1 && std::strcmp(argv[1], "--skip-slow") == 0;
    for (std::size_t n : {10000UL, 100000UL, 1000000UL}) {
        measure([n] {
            const auto x = reference::lorenz(n, 0.01);
            const auto t0 = std::chrono::steady_clock::now();
            const auto r = largest_lyapunov(x, 0.01);
            std::printf("lorenz %8zu points: exponent %.4f +- %.4f (Kantz %.4f), lag %zu, m %zu: %.2f s\n", n, r.exponent,
                        r.uncertainty, r.kantz_exponent, r.lag, r.dimension, seconds_since(t0));
        });
        if (n == 1000000 && skip_slow) continue;
        measure([n] {
            const auto x = reference::lorenz(n, 0.01);
            const auto t0 = std::chrono::steady_clock::now();
            const auto ev = classify_series(x, 0.01);
            std::printf("        full classification: %s, %s, in %.2f s\n", to_string(ev.label), exponent_text(ev).c_str(),
                        seconds_since(t0));
        });
        if (n > 100000) continue;
        measure([n] {
            const auto noisy = with_noise(reference::lorenz(n, 0.01), 0.05);
            const auto t0 = std::chrono::steady_clock::now();
            const auto en = classify_series(noisy, 0.01);
            std::printf("        with 5 %% noise: %s, %s, noise %.4f, in %.2f s (%s)\n", to_string(en.label),
                        exponent_text(en).c_str(), en.noise.relative, seconds_since(t0), en.noise_method.c_str());
        });
    }
    for (const std::vector<int>& coords : {std::vector<int>{0, 3, 6}, std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
        measure([&coords] {
            auto l96 = snake::lorenz96_twin(10);
            const Columns cols = snake::sample_observable(*l96, 0.05, 20000, coords, 50);
            const std::string name = "lorenz-96 (N = 10), " + std::to_string(coords.size()) + " coordinates, 20000 points";
            multivariate_case(name.c_str(), cols, 0.05);
        });
    }
    for (std::size_t n : {4000UL, 20000UL}) {
        measure([n] {
            auto l96 = snake::lorenz96_twin(40);
            const Columns cols = snake::sample_observable(*l96, 0.05, n, {}, 50);
            const std::string name = "lorenz-96 (N = 40), 40 coordinates, " + std::to_string(n) + " points";
            multivariate_case(name.c_str(), cols, 0.05);
        });
    }
    measure([] {
        snake::SimSpec spec;
        spec.cars = 5;
        spec.car.k = 5;
        spec.controller.a = 1;
        spec.numerics.duration = 300;
        spec.numerics.transient = 0;
        const snake::RunRecord r = snake::simulate(spec);
        const std::size_t T = r.samples(), W = static_cast<std::size_t>(r.wheels);
        Columns cols(W);
        for (std::size_t w = 0; w < W; ++w)
            for (std::size_t i = 0; i < T; ++i) cols[w].push_back(r.omega[i * W + w]);
        std::printf("robot, 5 cars, a 1, k 5, 300 s at 100 Hz (%zu samples, simulated in %.1f s)\n", T, r.wall_seconds);
        multivariate_case("        10 wheel speeds", cols, 0.01);
        const auto t0 = std::chrono::steady_clock::now();
        const Evidence ev = classify_series(cols[0], 0.01);
        std::printf("        one wheel: %s, in %.2f s\n", to_string(ev.label), seconds_since(t0));
    });
    return 0;
}
