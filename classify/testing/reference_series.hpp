// Reference series with known dynamics (logistic and Henon maps, the Lorenz flow, sines,
// white, AR(1) and 1/f noise, a damped oscillation), generated in code: for checking the
// classifier, in tests and benchmarks, and for users who want to check it themselves
// (bench/classify_references prints the table of docs/classify.md). The flows of
// classify/model_tests/reference_flows.hpp are sampled with sample_observable there.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <cmath>
#include <random>
#include <vector>

namespace snake::cls::reference {

inline std::vector<double> logistic(double r, std::size_t n, std::size_t skip = 1000) {
    std::vector<double> out;
    double x = 0.3;
    for (std::size_t i = 0; i < n + skip; ++i) {
        x = r * x * (1 - x);
        if (i >= skip) out.push_back(x);
    }
    return out;
}

inline std::vector<double> henon(std::size_t n) {
    std::vector<double> out;
    double x = 0.1, y = 0.1;
    for (std::size_t i = 0; i < n + 1000; ++i) {
        const double nx = 1 - 1.4 * x * x + y;
        y = 0.3 * x;
        x = nx;
        if (i >= 1000) out.push_back(x);
    }
    return out;
}

/// x(t) of the Lorenz system (10, 28, 8/3), RK4 with h = dt/10, sampled every dt.
inline std::vector<double> lorenz(std::size_t n, double dt) {
    double x = 1, y = 1, z = 1;
    const double h = dt / 10;
    auto f = [](double u, double v, double w, double& a, double& b, double& c) {
        a = 10 * (v - u);
        b = u * (28 - w) - v;
        c = u * v - 8.0 / 3 * w;
    };
    std::vector<double> out;
    for (std::size_t i = 0; i < n + 5000; ++i) {
        for (int s = 0; s < 10; ++s) {
            double a1, b1, c1, a2, b2, c2, a3, b3, c3, a4, b4, c4;
            f(x, y, z, a1, b1, c1);
            f(x + h / 2 * a1, y + h / 2 * b1, z + h / 2 * c1, a2, b2, c2);
            f(x + h / 2 * a2, y + h / 2 * b2, z + h / 2 * c2, a3, b3, c3);
            f(x + h * a3, y + h * b3, z + h * c3, a4, b4, c4);
            x += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
            y += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
            z += h / 6 * (c1 + 2 * c2 + 2 * c3 + c4);
        }
        if (i >= 5000) out.push_back(x);
    }
    return out;
}

inline std::vector<double> white(std::size_t n, unsigned seed = 1) {
    std::mt19937 g(seed);
    std::normal_distribution<double> nd;
    std::vector<double> out(n);
    for (double& v : out) v = nd(g);
    return out;
}

inline std::vector<double> ar1(std::size_t n, double phi, unsigned seed = 2) {
    std::mt19937 g(seed);
    std::normal_distribution<double> nd;
    std::vector<double> out;
    double a = 0;
    for (std::size_t i = 0; i < n; ++i) {
        a = phi * a + nd(g);
        out.push_back(a);
    }
    return out;
}

/// 1/f noise: a sum of AR(1) processes with time constants 2, 4, ..., 256 samples (equal
/// power per octave).
inline std::vector<double> pink(std::size_t n, unsigned seed = 3) {
    std::mt19937 g(seed);
    std::normal_distribution<double> nd;
    std::vector<double> out(n, 0.0);
    for (int k = 0; k < 8; ++k) {
        const double phi = 1 - std::pow(2.0, -k - 1), a = std::sqrt(1 - phi * phi);
        double s = 0;
        for (double& v : out) v += s = phi * s + a * nd(g);
    }
    return out;
}

template <class F>
std::vector<double> sampled(std::size_t n, double dt, F f) {
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(f(dt * static_cast<double>(i)));
    return out;
}

}  // namespace snake::cls::reference
