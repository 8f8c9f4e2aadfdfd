// Is a series stationary over its record? A chirp, a drifting frequency or a slowly growing
// amplitude is broadband and may be predictable, yet it is no chaotic attractor: its
// statistics change along the record. The test compares each statistic's variation between
// consecutive segments with what the series' own variability allows, measured inside the
// segments:
//
//   the series is cut into K consecutive segments (8 <= K <= 16), each of two halves of at
//   least kHalfPeriods mean periods; for each statistic s (the mean, ln of the standard
//   deviation, ln of the RMS frequency sqrt(var(diff x) / var(x)), Rice's mean frequency) the
//   segment values s_i = (s_i,a + s_i,b) / 2 and the halves' differences d_i = s_i,a - s_i,b
//   give F = var_i(s_i) / (mean_i(d_i^2) / 4). Where the halves are independent draws of one
//   distribution, both estimate the same variance and F follows Fisher's F(K - 1, K); a trend
//   over the record adds to the numerator only (a linear trend alone gives 4 (K^2 - 1) / 3:
//   84 at K = 8). Non-stationary where F exceeds the F(K - 1, K) quantile at 1e-3 / 3 (three
//   statistics tested).
//
// What it does not claim: a series too short for 8 segments of 2 x kHalfPeriods mean periods
// is not tested (tested = false, with why); a variation slower than the record itself, or a
// change that leaves the three statistics alone, is not seen.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace snake::cls {

/// Mean periods in each half-segment, at least (the halves' statistics must be independent
/// draws: several periods of the signal each).
inline constexpr double kHalfPeriods = 3;
/// The familywise false-alarm probability of the three statistics together.
inline constexpr double kStationarityAlpha = 1e-3;

struct Stationarity {
    bool tested = false;
    bool stationary = true;        ///< true where not tested
    int segments = 0;              ///< K
    std::string statistic;         ///< the statistic with the largest F relative to its threshold
    double f = 0;                  ///< its F
    double threshold = 0;          ///< the F(K - 1, K) quantile it was compared with
    double first = 0, last = 0;    ///< that statistic in the first and the last segment (mean, std; RMS frequency in cycles per time unit)
    std::string note;              ///< why not tested, or what changed (words for the reader)
};

/// The test above on x, sampled every dt, whose mean period is `period` samples (lyapunov.hpp's mean_period).
Stationarity stationarity_test(const std::vector<double>& x, std::size_t period, double dt = 1);

}  // namespace snake::cls
