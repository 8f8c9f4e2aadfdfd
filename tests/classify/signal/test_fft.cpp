// classify/signal/fft.hpp: real FFTs through per-thread cached plans: the DFT's values, the inverse,
// several lengths in turn, and the same results on every thread.
#include "classify/signal/fft.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>
#include <thread>

using snake::cls::irfft;
using snake::cls::rfft;

namespace {
std::vector<double> series(std::size_t n, unsigned seed) {
    std::mt19937 g(seed);
    std::normal_distribution<double> nd;
    std::vector<double> x(n);
    for (double& v : x) v = nd(g);
    return x;
}
}  // namespace

TEST_CASE("rfft is the discrete Fourier transform and irfft its inverse", "[classify]") {
    for (std::size_t n : {1UL, 2UL, 7UL, 64UL, 1000UL}) {
        const std::vector<double> x = series(n, static_cast<unsigned>(n));
        const auto X = rfft(x);
        REQUIRE(X.size() == n / 2 + 1);
        for (std::size_t k = 0; k < X.size(); ++k) {
            std::complex<double> dft = 0;
            for (std::size_t t = 0; t < n; ++t) dft += x[t] * std::polar(1.0, -2 * M_PI * double(k * t % n) / double(n));
            CHECK(std::abs(X[k] - dft) < 1e-9 * (1 + std::abs(dft)));
        }
        const auto y = irfft(X, n);
        REQUIRE(y.size() == n);
        for (std::size_t t = 0; t < n; ++t) CHECK(y[t] == Approx(x[t]).margin(1e-12));
    }
}

TEST_CASE("cached plans: lengths in turn, more lengths than are kept, and every thread give the same results", "[classify]") {
    const std::vector<double> a = series(8192, 1), b = series(1000, 2);
    const auto A = rfft(a), B = rfft(b);
    // other lengths in between (more than the cache keeps), then the first ones again
    for (std::size_t n = 100; n < 112; ++n) CHECK(irfft(rfft(series(n, 3)), n).size() == n);
    CHECK(rfft(a) == A);
    CHECK(rfft(b) == B);
    CHECK(irfft(A, 8192) == irfft(rfft(a), 8192));
    // a spectrum that is not the series' own is returned unchanged (the input is copied)
    const auto A2 = A;
    irfft(A, 8192);
    CHECK(A == A2);
    // on two other threads at once: the same, bit for bit
    std::vector<std::complex<double>> t1, t2;
    std::vector<double> i1;
    std::thread th1([&] { t1 = rfft(a); i1 = irfft(B, 1000); });
    std::thread th2([&] { t2 = rfft(a); });
    th1.join();
    th2.join();
    CHECK(t1 == A);
    CHECK(t2 == A);
    CHECK(i1 == irfft(B, 1000));
}

TEST_CASE("irfft refuses a spectrum too short for the length, and both an empty series", "[classify]") {
    CHECK_THROWS_AS(irfft(std::vector<std::complex<double>>(3), 8), std::invalid_argument);
    CHECK_THROWS_AS(irfft(std::vector<std::complex<double>>(1), 0), std::invalid_argument);
    CHECK_THROWS_AS(rfft(std::vector<double>()), std::invalid_argument);
}
