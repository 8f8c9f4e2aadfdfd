// The noise guard: iterated amplitude-adjusted Fourier-transform (IAAFT) surrogates keep a
// series' power spectrum and value distribution and destroy any deterministic nonlinear
// structure. A series whose nonlinear prediction error is not clearly below that of every
// surrogate is indistinguishable from a linear stochastic process: noise, not chaos.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "classify/embedding/embedding.hpp"

#include <cstdint>
#include <vector>

namespace snake::cls {

std::vector<double> iaaft(const std::vector<double>& x, std::uint64_t seed, int iterations = 50);

/// Mean squared error of a locally constant predictor `horizon` samples ahead in the
/// embedding (k nearest neighbours outside the Theiler window), relative to the variance.
double prediction_error(const std::vector<double>& x, std::size_t m, std::size_t lag, std::size_t horizon,
                        std::size_t theiler, std::size_t k = 4);

struct SurrogateTest {
    double data_error = 0;       ///< prediction error of the series
    double surrogate_min = 0;    ///< smallest among the surrogates
    double surrogate_mean = 0;
    int surrogates = 0;
    bool deterministic = false;  ///< data_error < all surrogates, by a margin (rank test, p = 1/(n+1))
};

/// The series a surrogate comparison uses: the first 8192 samples of x (a comparison, not an
/// estimate) and `count` IAAFT surrogates of them (seeds seed, seed + 1, ...). Made once and
/// shared by every statistic that is compared (surrogate_test, weak_determinism, the global
/// model's error in classify.cpp).
struct SurrogateSet {
    std::vector<double> head;
    std::vector<std::vector<double>> series;
};
SurrogateSet surrogate_set(const std::vector<double>& x, int count = 19, std::uint64_t seed = 7);

/// The weaker check for an oversampled series that the test above calls noise: in four short
/// embeddings (delays of a quarter of the lag, 4 and 8 coordinates, 1 and lag / 4 samples
/// ahead) the series' prediction error is below that of every one of the surrogates, in all
/// four at once (but not by the margin). One coordinate of a high-dimensional flow
/// (Lorenz-96, N = 10 and 40) passes; white, red, 1/f and transformed noise do not.
struct WeakDeterminism {
    bool below_all = false;                 ///< below every surrogate in every one of the embeddings
    double ratio_min = 0, ratio_max = 0;    ///< data error / best surrogate's, over the embeddings
};
WeakDeterminism weak_determinism(const SurrogateSet& set, std::size_t lag);

SurrogateTest surrogate_test(const SurrogateSet& set, std::size_t m, std::size_t lag, std::size_t horizon, std::size_t theiler);

/// Time-reversal asymmetry of a series against its surrogates: the other check for a series the
/// prediction test calls noise. A linear Gaussian process is time-reversible, and so is any
/// static transform of it, and so are its IAAFT surrogates; deterministic dissipative chaos is
/// generally not (Lorenz-96 seen in one coordinate rises and falls at different rates, where its
/// prediction error does not beat the surrogates'). The statistic (Theiler et al. 1992) is
/// Q(tau) = <(r_{t+tau} - r_t)^3> / <(r_{t+tau} - r_t)^2>^{3/2} of the series' ranks r (so that
/// no static monotone transform of the values changes it), at delays tau of 1, a quarter, half
/// and one lag. A linear process driven by skewed noise is irreversible too: a significant
/// asymmetry says "not a transformed linear Gaussian process", not "deterministic".
struct TimeAsymmetry {
    bool significant = false;  ///< at some delay outside every surrogate's Q and > kAsymmetryZ of their spread from their mean
    double q = 0, z = 0;       ///< at the delay with the largest |z|: the series' Q, (Q - surrogates' mean) / their standard deviation
    std::size_t tau = 0;       ///< that delay (samples)
    std::size_t column = 0;    ///< of several columns: the column it was found in
};
constexpr double kAsymmetryZ = 6;

/// Q(tau) of the ranks of x (time_asymmetry's statistic), one value per delay.
std::vector<double> rank_asymmetry(const std::vector<double>& x, const std::vector<std::size_t>& taus);
/// The delays of the asymmetry check for a series with this lag: 1, lag / 4, lag / 2, lag (distinct).
std::vector<std::size_t> asymmetry_delays(std::size_t lag);
/// The verdict from the data's Q at each delay and every surrogate's (surrogates x delays).
TimeAsymmetry judge_asymmetry(const std::vector<double>& data_q, const std::vector<std::vector<double>>& surrogate_q,
                              const std::vector<std::size_t>& taus);
/// a says more than b: significant where b is not, or as significant with a larger |z|.
bool more_telling(const TimeAsymmetry& a, const TimeAsymmetry& b);
/// The check on a scalar series' surrogate set.
TimeAsymmetry time_asymmetry(const SurrogateSet& set, std::size_t lag);

}  // namespace snake::cls
