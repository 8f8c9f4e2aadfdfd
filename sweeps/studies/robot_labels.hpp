// Labels of a robot run from the angular velocities of its wheels (and, optionally, a
// signal of the tail's sideways swing): stationary, oscillating, straight, meandering,
// irregular, chaotic, decided in that order by
//   1. stationary: mean |omega| below still_omega;
//   2. oscillating: |mean omega| below oscillating_ratio x mean |omega| (forth and back);
//   3. straight: the std of every car's left-right difference below sync_ratio x mean |omega|;
//   4. meandering: the last car's left-right difference has >= swing_share of its power in
//      spectral lines and the 0-1 test of the swing gives K < 0.5;
//   5. otherwise the residual class: irregular (moving, neither straight nor a regular swing,
//      chaos not shown), or chaotic where the swing's largest Lyapunov exponent is resolved
//      from the data and positive beyond its error (classify/exponents/lyapunov.hpp, the length rule of
//      label_stages.hpp). One coordinate of the train's many-body flow seldom resolves one:
//      the model's own exponent (sweeps/studies/model_chaos.hpp, run on every residual run of
//      a sweep by default) then decides between irregular and chaotic (sweeps/file/label_sweep.hpp).
// Robot-specific; the general classifier (classify/labels/classify.hpp) knows nothing of wheels.
//
// Errors: throws nothing but std::bad_alloc; data that cannot be labelled gets a label that
// says so (error, undetermined) with the reason.
#pragma once

#include "classify/labels/label.hpp"

#include <limits>
#include <string>
#include <vector>

namespace snake::cls {

struct RobotThresholds {
    double still_omega = 0.5;        ///< rad/s: mean |omega| below this: stationary
    double oscillating_ratio = 0.2;  ///< |mean omega| / mean |omega| below this: oscillating
    double sync_ratio = 0.05;        ///< std(left - right) / mean |omega| below this: synchronized wheels
    double swing_share = 0.5;        ///< share of the L-R difference's power in its lines above this: a regular swing
};

struct RobotEvidence {
    // Every number is NaN where it was not computed or does not apply (a stationary run has
    // no swing, a meandering one no exponent, a run without a spectral line no dominant
    // frequency): never a 0 that reads as a measurement.
    static constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
    RobotLabel label = RobotLabel::stationary;
    double mean_omega = kNotComputed, mean_abs_omega = kNotComputed;
    double sync = kNotComputed;          ///< std(left - right) / mean |omega|, averaged over cars (moving runs)
    double swing_freq = kNotComputed;    ///< dominant frequency of the left-right difference (moving runs with a line)
    double swing_phase = kNotComputed;   ///< phase of the right wheel relative to the left at swing_freq (pi: anti-phase)
    /// 1/s: the swing's largest exponent for a residual run whose swing, as a series, is chaotic
    /// (classify_series: deterministic against its surrogates, the exponent resolved; one
    /// coordinate of the train's many-body flow seldom is; the model tests measure it on the
    /// model); NaN otherwise
    double lyapunov = kNotComputed;
    double k01 = kNotComputed;           ///< 0-1 test of the swing (runs that are neither still, oscillating nor straight)
    double dominant_freq = kNotComputed; ///< of the head car's left wheel, if its spectrum has a line
    double spectral_entropy = kNotComputed;
    std::string reason;
};

/// omega: row-major T x W (W = 2 per car: left, right); from the samples after the transient.
/// swing (optional, T samples): a smooth signal of the lateral swing, e.g. the last joint's
/// yaw; the 0-1 test and the exponent of chaotic runs use it (else the last car's
/// left-right wheel difference, which carries the wheels' fast modulation).
RobotEvidence classify_robot(const std::vector<double>& omega, std::size_t wheels, double dt, const RobotThresholds& th = {},
                             const std::vector<double>* swing = nullptr);

/// Steps 1-4 only (no exponent: cheap): the label is irregular for the residual class. What a
/// sweep asks to decide whether a run needs the model tests (model_tests = "residual").
RobotEvidence classify_robot_motion(const std::vector<double>& omega, std::size_t wheels, double dt,
                                    const RobotThresholds& th = {}, const std::vector<double>* swing = nullptr);

/// True for the residual class (irregular or chaotic): the runs whose chaos only an exponent decides.
inline bool residual(RobotLabel label) { return label == RobotLabel::irregular || label == RobotLabel::chaotic; }

}  // namespace snake::cls
