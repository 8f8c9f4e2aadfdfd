// Classifier benchmark, one core: the largest Lyapunov exponent of Lorenz x(t) (dt = 0.01)
// for 1e4, 1e5 and 1e6 points and the whole classification at 1e4 and 1e5; the same with 5 %
// measurement noise (noise estimate and reduction included); several observables at once
// (Lorenz-96, N = 10, in 3 and in 10 coordinates, 2e4 points).
#include "classify/classify.hpp"
#include "classify/multivariate.hpp"
#include "classify/reference_flows.hpp"
#include "classify/reference_series.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main() {
    for (std::size_t n : {10000UL, 100000UL, 1000000UL}) {
        const auto x = snake::cls::reference::lorenz(n, 0.01);
        auto t0 = std::chrono::steady_clock::now();
        const auto r = snake::cls::largest_lyapunov(x, 0.01);
        std::printf("lorenz %8zu points: exponent %.4f +- %.4f (Kantz %.4f), lag %zu, m %zu: %.2f s\n", n, r.exponent,
                    r.uncertainty, r.kantz_exponent, r.lag, r.dimension, seconds_since(t0));
        if (n <= 100000) {
            t0 = std::chrono::steady_clock::now();
            const auto ev = snake::cls::classify_series(x, 0.01);
            std::printf("        full classification: %s in %.2f s\n", ev.label.c_str(), seconds_since(t0));
            // 5 % Gaussian measurement noise
            std::vector<double> noisy = x;
            double mean = 0, var = 0;
            for (double v : x) mean += v / static_cast<double>(n);
            for (double v : x) var += (v - mean) * (v - mean) / static_cast<double>(n);
            std::mt19937 g(1);
            std::normal_distribution<double> e(0, 0.05 * std::sqrt(var));
            for (double& v : noisy) v += e(g);
            t0 = std::chrono::steady_clock::now();
            const auto en = snake::cls::classify_series(noisy, 0.01);
            std::printf("        with 5 %% noise: %s, exponent %.4f, noise %.4f, in %.2f s (%s)\n", en.label.c_str(),
                        en.lyapunov.exponent, en.noise.relative, seconds_since(t0), en.noise_method.c_str());
        }
    }
    for (const std::vector<int>& coords : {std::vector<int>{0, 3, 6}, std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
        auto l96 = snake::lorenz96_twin(10);
        l96->advance_reference(50);
        snake::cls::Columns cols(coords.size());
        for (int i = 0; i < 20000; ++i) {
            l96->advance_reference(0.05);
            const auto o = l96->observable(false);
            for (std::size_t c = 0; c < coords.size(); ++c) cols[c].push_back(o[static_cast<std::size_t>(coords[c])]);
        }
        const auto t0 = std::chrono::steady_clock::now();
        const auto ev = snake::cls::classify_multivariate(cols, 0.05);
        std::printf("lorenz-96 (N = 10), %2zu coordinates, 20000 points: %s, %zu embedding coordinates, in %.2f s\n",
                    coords.size(), ev.label.c_str(), ev.lyapunov.dimension, seconds_since(t0));
    }
    return 0;
}
