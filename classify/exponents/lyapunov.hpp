// The largest Lyapunov exponent of a scalar series from the divergence of nearby
// trajectories in a delay embedding (Rosenstein et al. 1993; Kantz 1994), with a kd-tree
// neighbour search, a Theiler window, and an automatic choice of the linear scaling region.
//
// Errors: throws nothing but std::bad_alloc; a series too short or too regular for the
// divergence curve gives ok = false.
#pragma once

#include "classify/embedding/embedding.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace snake::cls {

struct DivergenceCurve {
    std::vector<double> steps;     ///< k (samples)
    std::vector<double> mean_log;  ///< <ln d(k)>
    std::size_t fit_first = 0, fit_last = 0;  ///< the scaling region, inclusive
    double random_level = 0;       ///< <ln d> of pairs of delay vectors far apart in time: where the curve saturates
};

/// The divergence resolves an exponent only where the nearest neighbours are at least ten
/// times closer than unrelated pairs of delay vectors (a range of ln 10 e-folds below the
/// saturation level): else the curve saturates before it can show a scaling region, and its
/// slope says nothing about the exponent. Partially observed high-dimensional chaos (Lorenz-96
/// in 3 of 10, or 10 of 40, coordinates: a factor of 3.3-6.2) gave slopes from -61 % to +419 %
/// of the exponent; every series whose neighbours were 14 or more times closer gave it within
/// the method's usual error (docs/classify.md, "Resolution").
inline constexpr double kMinDivergenceRange = 2.302585092994046;  // ln 10
/// Nor where they are more than 1e9 times closer: the series revisits its states to rounding
/// (a periodic orbit sampled in step with its period: a sine at 100 samples a period and its
/// copy 7 samples later were 1e15 times closer), and the divergence from there measures
/// rounding and jumps (two phase jumps gave a clean "exponent" of 1.5 per time unit), not an
/// exponent. A chaotic series cannot come that close: the neighbours among 10^5 points of a
/// one-dimensional map are about 1e5 times closer, in float data (a quantum of 6e-8) 1e7 at most.
inline constexpr double kMaxDivergenceRange = 20.72326583694641;  // ln 1e9

/// Nor does a slope that depends on the embedding: with more coordinates (two more delays of
/// a scalar, one more per column of a mixed embedding) it may differ by at most this fraction.
/// Measured: Lorenz x 0-3 %, Mackey-Glass 2-11 %; one site of a logistic lattice 28-29 % and the
/// last joint yaw of the chaotic robot 83 %, whose slopes fall on with every coordinate added
/// (docs/classify.md, "Resolution").
inline constexpr double kMaxDimensionDrift = 0.2;
/// Where the slope depends on the embedding at the chosen dimension, three consecutive
/// dimensions above it whose slopes agree within this fraction (largest over smallest minus 1)
/// are a plateau: the attractor unfolded only from a few delays more (plateau_dimension).
inline constexpr double kPlateauSpread = 0.10;
/// Reference points of that second curve (Rosenstein's only): enough for a slope to compare
/// (Lorenz x, 10^5 points: 0.8791 against 0.8799 from 20,000) at a fraction of the time.
inline constexpr std::size_t kCheckReferences = 2000;

/// Delay coordinates at least for a flow's divergence (a lag of 2 samples or more, the
/// dimension taken from the data), whatever the false neighbours say: a flow's chaotic attractor has more
/// than two dimensions, which two delays cannot unfold. Thomas' flow in x at 50 samples per
/// period: 2 chosen, the slope 0.051 against 0.0275 with 4. Noise has a steady slope in 3
/// delays too (a swing of random phase: tests/sweeps/studies/test_robot_labels.cpp): the
/// series' surrogate test, not the slope, tells it apart.
inline constexpr std::size_t kMinFlowDimension = 3;

struct LyapunovResult {
    double exponent = 0;           ///< per time unit (slope / dt)
    double uncertainty = 0;        ///< per time unit: spread of the slope over the region's halves and its fit error
    DivergenceCurve rosenstein, kantz;
    double kantz_exponent = 0;
    std::size_t lag = 0, dimension = 0, theiler = 0;
    /// e-folds from the nearest neighbours' mean log distance up to unrelated pairs'
    /// (rosenstein.random_level - rosenstein.mean_log[0]); 0 without a curve
    double range = 0;
    /// The same estimate in an embedding with more coordinates (check_dimension; NaN: not checked)
    double check_exponent = std::numeric_limits<double>::quiet_NaN();
    std::size_t check_dimension = 0;
    /// The chosen dimension where a plateau above it replaced the estimate (plateau_dimension; 0: none)
    std::size_t plateau_from = 0;
    bool ok = false;
    /// Why not ok, as a code (control flow) beside `note` (the words for the reader).
    enum class Status { ok, too_few_points, no_neighbours, not_run } status = Status::not_run;
    std::string note;
    /// True if the curve starts far enough below saturation to resolve an exponent (and not at
    /// the rounding floor of exact recurrences) and, where it was checked, the slope does not
    /// depend on the embedding.
    bool resolved() const {
        return ok && range >= kMinDivergenceRange && range <= kMaxDivergenceRange &&
               !(std::fabs(check_exponent - exponent) > kMaxDimensionDrift * std::fabs(exponent));
    }
};

struct LyapunovOptions {
    std::size_t lag = 0;           ///< 0: from the data
    std::size_t dimension = 0;     ///< 0: from the data (for a flow at least kMinFlowDimension)
    std::size_t theiler = 0;       ///< 0: lag x dimension, at least the mean period estimate
    std::size_t max_steps = 0;     ///< divergence curve length; 0: automatic (3 mean periods, lengthened until it levels off)
    std::size_t max_references = 20000;  ///< reference points used (evenly spread)
    bool kantz = true;                   ///< also Kantz's curve (the second estimate; most of the cost in a wide embedding)
};

/// "" if r resolves an exponent, else why not ("not resolved: the nearest neighbours are only
/// 5.5 times closer than unrelated points ...").
std::string unresolved_reason(const LyapunovResult& r);

LyapunovResult largest_lyapunov(const std::vector<double>& x, double dt, const LyapunovOptions& opt = {});

/// Sets r.check_exponent: largest_lyapunov of the same series (opt as for r) with r's lag and
/// Theiler window, two delays more, at most kCheckReferences reference points, without Kantz's curve.
void check_dimension(LyapunovResult& r, const std::vector<double>& x, double dt, LyapunovOptions opt = {});

/// Where check_dimension found r's slope depending on the embedding: the slopes with one to four
/// delays more than r.dimension (as check_dimension computes them); the first three consecutive
/// dimensions whose slopes agree within kPlateauSpread replace r's estimate (the middle one's
/// slope and dimension, the third's as the check, the uncertainty at least half the three's
/// spread; plateau_from = the dimension first chosen). True if one was found (r is then
/// resolved() if its range allows); else r is unchanged. A slope that falls on with every delay
/// added (one site of a lattice, the robot's yaw, Thomas' flow) has no plateau.
bool plateau_dimension(LyapunovResult& r, const std::vector<double>& x, double dt, LyapunovOptions opt = {});

/// True once a divergence curve has come within a factor e of its saturation level (the mean
/// log distance of unrelated pairs of delay vectors).
bool divergence_saturated(const DivergenceCurve& c);

/// divergence_exponent over at most 400 samples first, the curve then lengthened (doubled, up
/// to min(2000, n / 10) samples) until it has levelled off: a slow divergence (Mackey-Glass: one e-fold in 200 samples) is
/// otherwise fitted on its early bend only and comes out several times too fast.
LyapunovResult saturated_divergence_exponent(const Embedding& e, double dt, std::size_t theiler, std::size_t steps,
                                             std::size_t max_references = 20000, bool kantz = true);

/// The exponent from the divergence of nearest neighbours in a given embedding (any delay
/// vectors: a scalar's, or a mixed embedding of several series, classify/labels/multivariate.hpp):
/// Rosenstein's curve over `steps` samples (clamped to 12..min(2000, n/10)) with Kantz's as
/// a second estimate; neighbours closer in time than `theiler` samples are not neighbours.
LyapunovResult divergence_exponent(const Embedding& e, double dt, std::size_t theiler, std::size_t steps,
                                   std::size_t max_references = 20000, bool kantz = true);

/// The Theiler window (samples) of an embedding of a series of n samples whose mean period is
/// `period` samples (mean_period): lag x dimension, at least the period (at most n / 20).
std::size_t theiler_window(std::size_t period, std::size_t n, std::size_t lag, std::size_t dimension);

/// The mean period in samples: twice the mean spacing of the series' crossings of its mean,
/// counted with hysteresis (robust to measurement noise); the length of x if it never crosses.
std::size_t mean_period(const std::vector<double>& x);

/// The scaling region of a divergence curve: the longest stretch before saturation whose
/// points lie on a line (R^2 >= 0.99), preferring early, steep stretches. Returns the slope.
double fit_scaling_region(DivergenceCurve& c, double* slope_error);

}  // namespace snake::cls
