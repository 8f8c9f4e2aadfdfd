// The decision steps of a series' label, in order, shared by classify_series (one coordinate,
// classify.hpp) and classify_multivariate (several columns, multivariate.hpp). Each stage
// takes its evidence, already measured by the caller, and decides (a Verdict: the label, the
// rule that gave it and the reason in words) or passes to the next:
//   1. settled_stage: fixedpoint;
//   2. line_stage: periodic or quasiperiodic where sharp lines hold the power;
//   3. broadband_stage: chaotic (a positive exponent, resolved), undetermined (split evidence,
//      or a positive exponent whose value is not resolved: chaos not shown) or noise, from the
//      surrogate test's verdict and the exponent;
//   4. stationarity_stage: a chaotic or undetermined verdict becomes undetermined (not
//      stationary) where the series' statistics change along the record (stationarity.hpp);
//   5. revisit_noise: a noise verdict becomes undetermined where the series is weakly
//      deterministic (one coordinate) or time-irreversible against the surrogates.
// What the exponent means for a verdict (measured, not resolved, not applicable) follows from
// the rule: exponent_status.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "classify/labels/label.hpp"

#include "classify/exponents/global_model.hpp"
#include "classify/exponents/jacobians.hpp"
#include "classify/exponents/lyapunov.hpp"
#include "classify/signal/stationarity.hpp"
#include "classify/embedding/surrogates.hpp"

#include <optional>
#include <cmath>
#include <string>

namespace snake::cls {

struct Thresholds {
    double fixedpoint_tail = 1e-3;   ///< tail spread / total spread below this: fixedpoint
    double line_share = 0.90;        ///< power in spectral lines above this: regular
    double surrogate_margin = 0.8;   ///< data prediction error < margin x best surrogate: deterministic
};

/// Where the exponent a label uses comes from: the Jacobians of an accepted global model
/// (global_model.hpp), the local maps of a flow in its delay embedding where they pass the
/// flow's checks (jacobians.hpp), or the divergence of nearest neighbours (lyapunov.hpp).
enum class ExponentMethod { model, local_maps, divergence };
/// "model", "local_maps", "divergence" (the JSON spelling).
const char* to_string(ExponentMethod method);

/// A flow seen in one coordinate (or several) resolves an exponent, by the divergence or by
/// local maps, only from a series of at least this many mean periods (the goal of the
/// robustness matrix, docs/validation/classify.md: at 25 periods Roessler's local maps were
/// 40 % high and Mackey-Glass' divergence 145 %). A global model (a map's delay vector, every
/// coordinate of a flow) is fitted to every sample and needs no such length.
inline constexpr double kMinMeanPeriods = 50;

/// A series that beats no linear stochastic surrogate is called noise only if it is not itself
/// predictable: its prediction error (at the surrogate test's horizon, a fraction of its
/// variance) at least this. A few periods of a sine (or any smooth signal whose spectral lines
/// the record does not resolve) are predicted to 0.1 % and so are their surrogates; the test
/// then says nothing. Noise, white or red or a random walk, leaves 30-130 % unpredicted.
inline constexpr double kNoiseMinError = 0.05;

/// Nor is a series called noise that is smooth at its sampling (its measurement-noise estimate,
/// noise.hpp, below this fraction of its spread in every column: what reduce_noise calls
/// negligible) and shorter than kMinMeanPeriods: the surrogate test compares predictions from
/// neighbours, and a few periods hold too few recurrences for a deterministic signal to be
/// predicted better than its surrogates (3 periods of two incommensurate sines: 62 % of the
/// variance unpredicted, as much as its surrogates). Sampled noise that is rough (white, AR(1),
/// a random walk, 1/f noise) keeps a measurable level; smooth noise observed this briefly is
/// undetermined too.
inline constexpr double kSmoothNoiseLevel = 1e-3;

struct ExponentChoice {
    double value = 0, uncertainty = 0;  ///< per time unit
    ExponentMethod method = ExponentMethod::divergence;
    double mean_periods = 0;  ///< the series' length in mean periods (lyapunov.hpp's mean_period)
};
/// The model's exponent if the model was accepted, else the local maps' if accepted, else the
/// divergence's; mean_periods: the series' length in mean periods.
ExponentChoice choose_exponent(const ModelExponent& model, const JacobianExponent& local_maps, const LyapunovResult& divergence,
                               double mean_periods);

/// The rule that decided a label.
enum class Rule {
    settled,            ///< fixedpoint
    lines,              ///< periodic, quasiperiodic
    chaotic,            ///< broadband, deterministic, positive exponent, its value resolved
    unresolved,         ///< undetermined: broadband, deterministic, a positive exponent whose value is not resolved
    non_stationary,     ///< undetermined: broadband and deterministic, but the statistics change along the record
    split,              ///< undetermined: deterministic, but the exponent is not positive beyond its error
    weak_determinism,   ///< undetermined: below every surrogate in short embeddings, not by the margin
    time_irreversible,  ///< undetermined: not predictable, but time-irreversible against the surrogates
    surrogates,         ///< noise: not distinguishable from linear stochastic surrogates
    smooth,             ///< undetermined: no better predicted than the surrogates, but predictable: no noise
    contested_lines,    ///< undetermined: sharp lines, but the local maps find a positive exponent above the flow's zero one
};

struct Verdict {
    Label label = Label::undetermined;
    Rule rule = Rule::surrogates;
    std::string reason;
};

/// 1. Settled: a fixedpoint verdict with `evidence` as its reason, else none.
std::optional<Verdict> settled_stage(bool settled, const std::string& evidence);

/// 2. Lines: where the power share in sharp lines (`sharp_share`, of the series or the least
/// of the columns) reaches the threshold, periodic (one independent frequency) or
/// quasiperiodic (two or more); `columns`: the share is the least of several columns'.
std::optional<Verdict> line_stage(double sharp_share, int independent, const Thresholds& th, bool columns);

/// The exponent is positive beyond twice its uncertainty (what every verdict of chaos asks first).
inline bool positive_beyond_error(double value, double uncertainty) { return value > 0 && value > 2 * uncertainty; }

/// The words a verdict's reason ends with where lines were overruled (lines_overruled):
/// "; 95 % of the power in sharp lines, overruled by ..."; `columns`: the share is the least column's.
std::string lines_overruled_reason(double sharp_share, ExponentMethod method, bool columns);

/// An exponent this many e-folds per mean period, at least, counts against sharp lines
/// (lines_overruled): slower growth is not told apart from a torus' neutral directions.
inline constexpr double kMinExponentPerPeriod = 0.05;

/// 2a. Sharp lines overruled: true where the exponent is a resolved positive one from a fitted
/// model or from local maps that passed the flow's check (their zero exponent found), positive
/// beyond twice its error and at least kMinExponentPerPeriod e-folds per mean period
/// (`period`: time units). Phase-coherent chaos with a slow exponent (Sprott's K, L, O, I,
/// Roessler at c = 10) holds 90 % of its power in lines sharp at 400 periods; a limit cycle's
/// or a torus' largest exponent is zero. The divergence alone never overrules lines.
bool lines_overruled(const ExponentChoice& e, const LyapunovResult& divergence, double period);

/// 2b. Sharp lines contested: where they are not overruled, but the local maps found the
/// flow's zero exponent below a positive largest one at both spans (at least
/// kMinExponentPerPeriod e-folds per mean period each) and failed only because the two spans'
/// values differ (JacobianExponent::Status::span_dependent), the lines do not decide either: a
/// limit cycle's largest exponent is its zero one, a torus' too. The verdict is then
/// undetermined (Rule::contested_lines) with both values, else none. (Sprott's flow L at 15
/// samples per period: 94 % in lines, a period-2 orbit to the spectrum, maps 0.086 and 0.073 with
/// the second at 0.002: was "periodic"; its exponent is 0.064.) `period`: time units.
std::optional<Verdict> contested_lines_stage(const Verdict& lines, const JacobianExponent& local_maps, double period);

/// The surrogate test's verdict as the broadband stage reads it: deterministic or not, and
/// the errors it compared in words ("prediction error A vs >= B for surrogates; ...").
struct Determinism {
    bool deterministic = false;
    std::string errors;
    /// the data's prediction error against which noise is judged (a fraction of the variance;
    /// NaN: not judged, kNoiseMinError does not apply)
    double data_error = std::nan("");
    /// the largest measurement-noise level of a column, a fraction of its spread (NaN: a column
    /// is not oversampled, no level; kSmoothNoiseLevel does not apply)
    double noise_level = std::nan("");
};

/// 3. Broadband: chaotic if deterministic and the exponent is positive beyond twice its
/// uncertainty and its value is resolved (exponent_unresolved); undetermined if deterministic
/// and positive but not resolved (Rule::unresolved: chaos is not shown, the reason says what is
/// missing), or deterministic but not positive (Rule::split); else noise, unless the data are
/// themselves predictable (d.data_error below kNoiseMinError) or smooth and short
/// (d.noise_level below kSmoothNoiseLevel, fewer than kMinMeanPeriods): Rule::smooth, undetermined.
/// `line_share`: the power share in lines, for the reason.
Verdict broadband_stage(const Determinism& d, double line_share, const ExponentChoice& e, const LyapunovResult& divergence);

/// 4. Stationarity: a chaotic, unresolved or split verdict becomes undetermined
/// (Rule::non_stationary) where the test found the statistics changing along the record (a
/// chirp, a drifting frequency, a growing amplitude are no attractor); `whose`: "" or
/// "column 2: "; any other verdict, or a stationary or untested series, unchanged.
Verdict stationarity_stage(Verdict v, const Stationarity& s, const std::string& whose = "");

/// The checks a noise verdict is revisited with (either may be not run).
struct NoiseRevisit {
    const WeakDeterminism* weak = nullptr;  ///< one coordinate of an oversampled series (lag > 1)
    const TimeAsymmetry* asymmetry = nullptr;
    int surrogates = 0;                     ///< how many surrogates both were judged against
    double margin = 0.8;                    ///< the surrogate margin the chosen embedding missed
    std::string errors;                     ///< the prediction errors compared, in words
    std::string whose;                      ///< "" (one series) or "column 2 " (several)
};

/// 4. A noise verdict, revisited: undetermined (weak determinism first, then time
/// irreversibility) where a check found it; any other verdict unchanged.
Verdict revisit_noise(Verdict v, const NoiseRevisit& checks);

/// What the exponent is for a verdict: a measurement (chaotic, its value resolved), not
/// resolved (chaotic, but the divergence's slope is no exponent), or not applicable (every
/// other label); `why` says why not ("" for a measurement).
enum class ExponentUse { measured, not_resolved, not_applicable };
struct ExponentStatus {
    ExponentUse use = ExponentUse::not_applicable;
    std::string why;
};
ExponentStatus exponent_status(Rule rule, int independent, const ExponentChoice& e, const LyapunovResult& divergence);

/// "" if the chaotic label's exponent is resolved (the model's; the local maps' or a divergence
/// curve's from a series of at least kMinMeanPeriods, the divergence's also only where it starts
/// far enough below saturation: LyapunovResult::resolved), else why not, with what would
/// resolve it.
std::string exponent_unresolved(const ExponentChoice& e, const LyapunovResult& divergence);

/// For either kind of evidence (Evidence, MultivariateEvidence): the verdict and the exponent
/// kept in its fields, and the exponent read back from them.
template <class Ev>
Ev& record(Ev& ev, const Verdict& v) {
    ev.label = v.label;
    ev.rule = v.rule;
    ev.reason = v.reason;
    return ev;
}
template <class Ev>
void record(Ev& ev, const ExponentChoice& e) {
    ev.exponent = e.value;
    ev.uncertainty = e.uncertainty;
    ev.exponent_method = e.method;
    ev.mean_periods = e.mean_periods;
}
template <class Ev>
ExponentChoice exponent_choice(const Ev& ev) {
    return {ev.exponent, ev.uncertainty, ev.exponent_method, ev.mean_periods};
}

}  // namespace snake::cls
