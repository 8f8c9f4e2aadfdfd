// Several observables of one system at once: a mixed (multivariate) delay embedding, and the
// labels of classify.hpp decided on it. A robot run has ten wheel speeds and four joint
// angles; one wheel's omega alone can be chaotic and still look like noise to a scalar delay
// embedding, because a few delays of one coordinate cannot unfold a high-dimensional
// attractor while the other coordinates can.
//
// Embedding: every column is scaled to zero mean and unit standard deviation; its lag is
// chosen from its own mutual information (embedding.hpp); the delays per column are added
// greedily, one at a time to the column whose extra delay removes the most false nearest
// neighbours (Kennel's criteria on the mixed vectors), until under 1 % are false or the
// fraction levels off (the rule of choose_dimension), at most 3 per column and 24 in all.
// A delay vector ends at a common time t: column c contributes x_c(t), x_c(t - lag_c), ...
//
// Noise guard: multivariate IAAFT surrogates (Schreiber and Schmitz 2000: each column keeps
// its power spectrum and value distribution, and the cross-spectra between columns are kept
// by a common phase rotation) against a locally constant predictor, in the mixed embedding
// and in a short one (a quarter of each column's lag, 3 delays per column, at most 24 in all:
// a high-dimensional flow is predictable only over a short span), 1, lag/4 and lag samples
// ahead (lag: the columns' median); deterministic if at one of these six the data's mean
// error over the columns is below 0.8 x that of every one of 19 surrogates.
// With an accepted global model (global_model.hpp) the statistic is first the model's
// out-of-sample error against the surrogates' (the same degree fitted to each):
// deterministic if it is below 0.8 x every surrogate's; only if it is not, the locally
// constant predictor above decides.
// Exponent: the global model's where one is accepted, else classify/exponents/lyapunov.hpp's
// divergence_exponent on the mixed embedding.
//
// Errors: classify_multivariate throws std::invalid_argument for columns it cannot use (none,
// of different lengths, fewer than 200 points, a value not finite, a constant column, dt not
// > 0, too few points for the embedding), with the reason; nothing else but std::bad_alloc.
#pragma once

#include "classify/labels/classify.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace snake::cls {

using Columns = std::vector<std::vector<double>>;

struct MixedEmbedding {
    Embedding e;                        ///< the delay vectors (e.lag unused)
    std::vector<std::size_t> lags;      ///< per column
    std::vector<std::size_t> delays;    ///< coordinates per column (>= 1)
    std::size_t span = 0;               ///< max over columns of (delays - 1) x lag: row i ends at sample i + span
};

/// The mixed embedding of columns of equal length (used as given: scale them first).
MixedEmbedding mixed_embedding(const Columns& columns, const std::vector<std::size_t>& lags,
                               const std::vector<std::size_t>& delays);

/// Fraction of false nearest neighbours when column c gets one delay more.
double mixed_false_neighbours(const Columns& columns, const std::vector<std::size_t>& lags,
                              const std::vector<std::size_t>& delays, std::size_t c, std::size_t theiler);

/// Delays per column by the greedy false-neighbour rule (see above).
std::vector<std::size_t> choose_mixed_delays(const Columns& columns, const std::vector<std::size_t>& lags,
                                             std::size_t theiler);

/// Multivariate IAAFT surrogate of the columns (equal length).
Columns multivariate_iaaft(const Columns& columns, std::uint64_t seed, int iterations = 50);

/// Mean over the columns of the squared error of a locally constant predictor (k nearest
/// neighbours outside the Theiler window) `horizon` samples ahead, each relative to its
/// column's variance.
double mixed_prediction_error(const Columns& columns, const MixedEmbedding& m, std::size_t horizon,
                              std::size_t theiler, std::size_t k = 4);

struct MultivariateEvidence {
    Label label = Label::undetermined;
    Rule rule = Rule::surrogates;       ///< the stage that decided the label (label_stages.hpp)
    std::string reason;
    std::size_t n = 0;                  ///< samples per column
    double dt = 1;
    std::vector<std::size_t> lags, delays;
    std::size_t theiler = 0;
    /// As in Evidence: the exponent the label uses, "model" or "divergence" (local maps are not
    /// tried for several columns), the divergence
    /// estimate in the mixed embedding, and the model's attempt. The model is of the columns
    /// themselves for a flow (every lag > 1: their time derivative), of the mixed embedding for
    /// a map (every lag 1: the next delay vector).
    double exponent = 0, uncertainty = 0;
    ExponentMethod exponent_method = ExponentMethod::divergence;
    double mean_periods = 0;  ///< the median over the columns of their length in mean periods
    LyapunovResult lyapunov;
    ModelExponent model;
    JacobianExponent local_maps;  ///< not tried for several columns (note says so)
    bool model_guard = false;           ///< the guard's statistic was the model's error
    double model_error = 0, model_surrogate_min = 0;
    bool predictor_run = false;         ///< the locally constant predictor was run (no model, or the model's error did not decide)
    double k01 = 0;                     ///< median over the columns of the 0-1 test's K
    double line_share = 0;              ///< the smallest over the columns of the power share in sharp lines (SpectralSummary::sharp_share)
    int independent = 0;                ///< the most over the columns
    bool surrogates_run = false;
    double data_error = 0, surrogate_min = 0;  ///< at the deciding horizon (NaN: the predictor was not run)
    std::size_t horizon = 0;            ///< the deciding horizon (samples)
    bool guard_short = false;           ///< decided in the short embedding (lag / 4, 3 delays per column)
    int surrogates = 0;
    bool lines_overruled = false;       ///< every column's lines held the power, but a resolved positive exponent overruled them
    Stationarity stationarity;          ///< the column whose statistics change most along the record (stationarity.hpp)
    std::size_t stationarity_column = 0;
    TimeAsymmetry asymmetry;            ///< for a label still noise: the most asymmetric column against the surrogates
    bool asymmetry_run = false;
};

/// As exponent_status and lyapunov_not_applicable of classify.hpp.
ExponentStatus exponent_status(const MultivariateEvidence& e);
std::string lyapunov_not_applicable(const MultivariateEvidence& e);

/// Labels several series of one system together (each at least 200 points, all of the same
/// length, finite, not constant; throws std::invalid_argument otherwise).
MultivariateEvidence classify_multivariate(const Columns& columns, double dt, const Thresholds& th = {});

}  // namespace snake::cls
