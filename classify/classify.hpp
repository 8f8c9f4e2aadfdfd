// Labels with evidence.
//
// A general series: fixedpoint, periodic, quasiperiodic, chaotic or noise, decided by
//   1. fixedpoint: the last quarter varies by less than 1e-3 of the whole series' spread;
//   2. spectral lines carry >= 90 % of the power: periodic (one fundamental with its
//      harmonics) or quasiperiodic (two or more independent frequencies);
//   3. otherwise broadband: chaotic if the series beats all 19 IAAFT surrogates in
//      nonlinear prediction (deterministic) and its largest Lyapunov exponent is positive
//      beyond its uncertainty, else noise.
// The embedding, the 0-1 test K, the spectrum and the exponent are reported as evidence.
//
// A robot run (omega of all wheels): stationary, oscillating, straight, meandering, chaotic.
#pragma once

#include "classify/lyapunov.hpp"
#include "classify/spectrum.hpp"
#include "classify/surrogates.hpp"
#include "classify/zero_one.hpp"

#include <string>
#include <vector>

namespace snake::cls {

struct Thresholds {
    double fixedpoint_tail = 1e-3;   ///< tail spread / total spread below this: fixedpoint
    double line_share = 0.90;        ///< power in spectral lines above this: regular
    double surrogate_margin = 0.8;   ///< data prediction error < margin x best surrogate: deterministic
    // robot
    double still_omega = 0.5;        ///< rad/s: mean |omega| below this: stationary
    double oscillating_ratio = 0.2;  ///< |mean omega| / mean |omega| below this: oscillating
    double sync_ratio = 0.05;        ///< std(left - right) / mean |omega| below this: synchronized wheels
    double swing_share = 0.5;        ///< share of the L-R difference's power in its lines above this: a regular swing
};

struct Evidence {
    std::string label;
    std::size_t n = 0;
    double dt = 1;
    std::size_t lag = 0, dimension = 0, theiler = 0;
    LyapunovResult lyapunov;
    ZeroOneResult zero_one;
    SpectralSummary spectrum;
    SurrogateTest surrogates;
    bool surrogates_run = false;
    double tail_spread = 0;          ///< fixedpoint evidence
    std::string reason;
};

/// Throws std::invalid_argument for unusable input (too short, non-finite, constant).
Evidence classify_series(const std::vector<double>& x, double dt, const Thresholds& th = {});

struct RobotEvidence {
    std::string label;
    double mean_omega = 0, mean_abs_omega = 0;
    double sync = 0;                 ///< std(left - right) / mean |omega|, averaged over cars
    double swing_freq = 0;           ///< dominant frequency of the left-right difference
    double swing_phase = 0;          ///< phase of the right wheel relative to the left at swing_freq (pi: anti-phase)
    double lyapunov = 0, k01 = 0;
    double dominant_freq = 0;        ///< of the head car's left wheel
    double spectral_entropy = 0;
    std::string reason;
};

/// omega: row-major T x W (W = 2 per car: left, right); from the samples after the transient.
/// swing (optional, T samples): a smooth signal of the lateral swing, e.g. the last joint's
/// yaw; the 0-1 test and the exponent of chaotic runs use it (else the last car's
/// left-right wheel difference, which carries the wheels' fast modulation).
RobotEvidence classify_robot(const std::vector<double>& omega, std::size_t wheels, double dt, const Thresholds& th = {},
                             const std::vector<double>* swing = nullptr);

}  // namespace snake::cls
