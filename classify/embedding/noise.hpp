// Measurement noise in a scalar series: its level estimated from the data, and a nonlinear
// noise reduction before the Lyapunov exponent is measured (noise in the delay vectors
// otherwise makes nearby trajectories separate at once, and the divergence looks faster
// than the dynamics': the exponent is inflated).
//
// Level: for a series sampled finely compared with its own time scales (an oversampled
// flow: the lag chosen from its mutual information is > 1), the d-th difference of the
// signal is small (of order (omega dt)^d), while white measurement noise of variance s^2 gives
// a d-th difference of variance C(2d, d) s^2. The estimate is the smallest of
// sqrt(var(diff^d x) / C(2d, d)) over d = 1..6 (an upper bound that is tight once the signal's
// share is negligible). For a series that is not oversampled (a map, white noise) the
// differences do not separate noise from signal: no level is estimated, and nothing is done.
//
// Reduction: Schreiber's simple nonlinear noise reduction (Schreiber 1993, Phys. Rev. E 47,
// 2401): in a delay embedding of 7 coordinates spaced by a sixth of the lag, each sample's
// middle coordinate is replaced by its mean over all delay vectors within eps = 2.5 sqrt(7) s
// of its own; three passes, the level estimated again before each (so eps shrinks with it).
//
// Errors: throws nothing but std::bad_alloc; a series that is not oversampled gives
// estimated = false.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace snake::cls {

struct NoiseEstimate {
    bool estimated = false;        ///< false: not oversampled (lag 1), no level
    double level = 0;              ///< standard deviation of the noise, in the series' units
    double relative = 0;           ///< level / standard deviation of the series
    int order = 0;                 ///< the difference order that gave it
};

/// The measurement-noise level of x (lag: the delay chosen for x; 1 means not oversampled).
NoiseEstimate estimate_noise(const std::vector<double>& x, std::size_t lag);

struct NoiseReduction {
    NoiseEstimate before;          ///< the level of the series as given
    NoiseEstimate after;           ///< the level left after the passes (if any)
    int passes = 0;                ///< 0: not reduced (see method)
    std::vector<double> series;    ///< the reduced series (a copy of x if passes == 0)
    std::string method;            ///< what was done, in words
};

/// Longest stretch that is noise-reduced (the first samples): the reduced series, on which the
/// exponent is measured, is then this long.
constexpr std::size_t kMaxReduced = 32768;

/// Reduces the measurement noise of x if it has a measurable level (at least 1e-3 and at most
/// 0.3 of its standard deviation; larger is mostly noise, and a filter would invent structure).
/// Of a longer series only the first kMaxReduced samples are reduced and returned.
NoiseReduction reduce_noise(const std::vector<double>& x, std::size_t lag);

}  // namespace snake::cls
