#include "classify/signal/zero_one.hpp"

#include "base/constants.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace snake::cls {

namespace {

/// (1 / (N - n)) sum over j < N - n of (p[j+n] - p[j])^2 + (q[j+n] - q[j])^2: the mean square
/// displacement at lag n. Four running sums (j mod 4) added at the end: the additions no longer
/// wait on each other (the test 1.7x faster on a coupled-map lattice's columns), in an order
/// fixed by the code, not by the compiler's flags.
double mean_square_increment(const double* p, const double* q, std::size_t N, std::size_t n) {
    const std::size_t len = N - n;
    double m0 = 0, m1 = 0, m2 = 0, m3 = 0;
    std::size_t j = 0;
    for (; j + 4 <= len; j += 4) {
        const double a0 = p[j + n] - p[j], b0 = q[j + n] - q[j];
        const double a1 = p[j + 1 + n] - p[j + 1], b1 = q[j + 1 + n] - q[j + 1];
        const double a2 = p[j + 2 + n] - p[j + 2], b2 = q[j + 2 + n] - q[j + 2];
        const double a3 = p[j + 3 + n] - p[j + 3], b3 = q[j + 3 + n] - q[j + 3];
        m0 += a0 * a0 + b0 * b0;
        m1 += a1 * a1 + b1 * b1;
        m2 += a2 * a2 + b2 * b2;
        m3 += a3 * a3 + b3 * b3;
    }
    for (; j < len; ++j) {
        const double a = p[j + n] - p[j], b = q[j + n] - q[j];
        m0 += a * a + b * b;
    }
    return ((m0 + m1) + (m2 + m3)) / static_cast<double>(len);
}

}  // namespace

ZeroOneResult zero_one_test(const std::vector<double>& x0, std::size_t subsample, int n_c, std::uint64_t seed) {
    ZeroOneResult r;
    r.subsample = std::max<std::size_t>(1, subsample);
    std::vector<double> x;
    for (std::size_t i = 0; i < x0.size(); i += r.subsample) x.push_back(x0[i]);
    const std::size_t N = std::min<std::size_t>(x.size(), 5000);  // the test needs a few thousand points
    x.resize(N);
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / N;
    const std::size_t ncut = N / 10;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uc(kPi / 5, 4 * kPi / 5);
    std::vector<double> ks, p(N), q(N), D(ncut), nvec(ncut);
    std::iota(nvec.begin(), nvec.end(), 1.0);
    for (int ci = 0; ci < n_c; ++ci) {
        const double c = uc(rng);
        double ps = 0, qs = 0;
        for (std::size_t j = 0; j < N; ++j) {
            ps += x[j] * std::cos((j + 1) * c);
            qs += x[j] * std::sin((j + 1) * c);
            p[j] = ps;
            q[j] = qs;
        }
        for (std::size_t n = 1; n <= ncut; ++n) {
            double m = mean_square_increment(p.data(), q.data(), N, n);
            // modified MSD: remove the oscillating term of a non-zero mean
            D[n - 1] = m - mean * mean * (1 - std::cos(n * c)) / (1 - std::cos(c));
        }
        const double mn = std::accumulate(nvec.begin(), nvec.end(), 0.0) / ncut,
                     md = std::accumulate(D.begin(), D.end(), 0.0) / ncut;
        double sxy = 0, sxx = 0, syy = 0;
        for (std::size_t i = 0; i < ncut; ++i) {
            sxy += (nvec[i] - mn) * (D[i] - md);
            sxx += (nvec[i] - mn) * (nvec[i] - mn);
            syy += (D[i] - md) * (D[i] - md);
        }
        ks.push_back(syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0);
    }
    std::sort(ks.begin(), ks.end());
    r.K = ks[ks.size() / 2];
    r.K_spread = ks[3 * ks.size() / 4] - ks[ks.size() / 4];
    return r;
}

}  // namespace snake::cls
