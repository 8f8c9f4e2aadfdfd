// Labels with evidence.
//
// A general series: fixedpoint, periodic, quasiperiodic, chaotic or noise, decided by
//   1. fixedpoint: the last quarter varies by less than 1e-3 of the whole series' spread;
//   2. spectral lines carry >= 90 % of the power: periodic (one fundamental with its
//      harmonics) or quasiperiodic (two or more independent frequencies);
//   3. otherwise broadband: chaotic if the series beats all 19 IAAFT surrogates in
//      nonlinear prediction (deterministic: by the locally constant predictor, or by the
//      accepted global model's error), its largest Lyapunov exponent is positive beyond its
//      uncertainty and that exponent is resolved (label_stages.hpp exponent_unresolved: long
//      enough, neighbours close enough, independent of the embedding), and the series is
//      stationary (stationarity.hpp); undetermined if it is deterministic but the exponent is
//      not resolved or the series not stationary (chaos not shown: the reason says what is
//      missing), or the exponent is not positive beyond its error (split evidence: no label
//      is forced), or if an oversampled
//      series fails the margin but beats every surrogate in four short embeddings at once
//      (weak determinism: one coordinate of high-dimensional chaos), or if it is not
//      predictable but time-irreversible against the surrogates (not a transformed linear
//      Gaussian process: high-dimensional chaos, or non-Gaussian noise); else noise.
// The steps are the stages of classify/labels/label_stages.hpp, shared with the multivariate path.
// The embedding, the 0-1 test K, the spectrum and the exponent are reported as evidence.
// The exponent is the global model's (global_model.hpp) where one is accepted, else the
// divergence of nearest neighbours.
// The exponent (and the embedding dimension it uses) comes from the series after a nonlinear
// noise reduction where the data show measurement noise (classify/embedding/noise.hpp); the spectrum,
// the 0-1 test and the surrogate test see the series as given.
//
// The labels of a robot run are sweeps/studies/robot_labels.hpp.
//
// Errors: classify_series throws std::invalid_argument for a series it cannot classify (fewer
// than 200 points, a value that is not finite, a constant series, dt not > 0, too few points
// for the embedding chosen), with the reason; nothing else but std::bad_alloc.
#pragma once

#include "classify/labels/label.hpp"
#include "classify/labels/label_stages.hpp"

#include "classify/exponents/global_model.hpp"
#include "classify/exponents/lyapunov.hpp"
#include "classify/embedding/noise.hpp"
#include "classify/signal/spectrum.hpp"
#include "classify/embedding/surrogates.hpp"
#include "classify/signal/zero_one.hpp"

#include <string>
#include <vector>

namespace snake::cls {

struct Evidence {
    Label label = Label::undetermined;
    Rule rule = Rule::surrogates;    ///< the stage that decided the label (label_stages.hpp)
    std::size_t n = 0;
    double dt = 1;
    std::size_t lag = 0, dimension = 0, theiler = 0;
    /// The largest Lyapunov exponent the label uses (per time unit) and where it comes from:
    /// "model" (the Jacobians of a fitted global model, global_model.hpp; tried for a map, whose
    /// delay vector is its state), "local_maps" (local linear maps in the delay embedding of a
    /// flow, where they pass the flow's checks: jacobians.hpp) or "divergence" (of nearest
    /// neighbours, `lyapunov`).
    double exponent = 0, uncertainty = 0;
    ExponentMethod exponent_method = ExponentMethod::divergence;
    double mean_periods = 0;         ///< the series' length in mean periods (an exponent needs kMinMeanPeriods)
    LyapunovResult lyapunov;         ///< the divergence estimate (always computed)
    ModelExponent model;             ///< the model's attempt: accepted, or why not
    JacobianExponent local_maps;     ///< the local maps' attempt (a flow, lag >= 2): accepted, or why not
    bool model_guard = false;        ///< the model's error was also compared with the surrogates'
    double model_error = 0, model_surrogate_min = 0;
    NoiseEstimate noise;             ///< the series' measurement noise, as estimated
    std::string noise_method;        ///< what was done about it before the exponent
    ZeroOneResult zero_one;
    SpectralSummary spectrum;
    SurrogateTest surrogates;
    bool surrogates_run = false;
    WeakDeterminism weak;            ///< for an oversampled series the surrogate test calls noise
    bool weak_run = false;
    bool lines_overruled = false;    ///< sharp lines held the power, but a resolved positive exponent overruled them (label_stages.hpp)
    Stationarity stationarity;       ///< broadband series: do the statistics change along the record?
    TimeAsymmetry asymmetry;         ///< for a series still called noise: time-reversal asymmetry against the surrogates
    bool asymmetry_run = false;
    double tail_spread = 0;          ///< fixedpoint evidence
    std::string reason;
};

/// max - min of x[from, to) (the fixedpoint test: the tail's range against the whole's).
double value_range(const std::vector<double>& x, std::size_t from, std::size_t to);

/// What the exponent is for this label (label_stages.hpp): a measurement (chaotic, resolved),
/// not resolved, or not applicable, with why not.
ExponentStatus exponent_status(const Evidence& e);
/// exponent_status(e).why: "" if the largest Lyapunov exponent means something for this label,
/// else why it does not ("fixed point", "line spectrum", "noise: ...", "not resolved: ..."):
/// the exponent is then shown as not applicable, its computed value only as a diagnostic.
std::string lyapunov_not_applicable(const Evidence& e);

/// Throws std::invalid_argument for unusable input (too short, non-finite, constant).
Evidence classify_series(const std::vector<double>& x, double dt, const Thresholds& th = {});

}  // namespace snake::cls
