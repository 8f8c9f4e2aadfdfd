// Classifier benchmark: the largest Lyapunov exponent of Lorenz x(t) (dt = 0.01) for 1e4,
// 1e5 and 1e6 points on one core, and the whole classification at 1e4 and 1e5.
#include "classify/classify.hpp"

#include "classify/reference_series.hpp"

#include <chrono>
#include <cstdio>

int main() {
    for (std::size_t n : {10000UL, 100000UL, 1000000UL}) {
        const auto x = snake::cls::reference::lorenz(n, 0.01);
        auto t0 = std::chrono::steady_clock::now();
        const auto r = snake::cls::largest_lyapunov(x, 0.01);
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("lorenz %8zu points: exponent %.4f +- %.4f (Kantz %.4f), lag %zu, m %zu: %.2f s\n", n, r.exponent,
                    r.uncertainty, r.kantz_exponent, r.lag, r.dimension, t);
        if (n <= 100000) {
            t0 = std::chrono::steady_clock::now();
            const auto ev = snake::cls::classify_series(x, 0.01);
            std::printf("        full classification: %s in %.2f s\n", ev.label.c_str(),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
    }
    return 0;
}
