#include "classify/labels/label_stages.hpp"

#include <algorithm>
#include <cstdio>

namespace snake::cls {

namespace {
std::string num(double v) { return std::to_string(v); }
}  // namespace

const char* to_string(ExponentMethod method) {
    switch (method) {
        case ExponentMethod::model: return "model";
        case ExponentMethod::local_maps: return "local_maps";
        case ExponentMethod::divergence: return "divergence";
    }
    return "divergence";
}

ExponentChoice choose_exponent(const ModelExponent& model, const JacobianExponent& local_maps, const LyapunovResult& divergence,
                               double mean_periods) {
    if (model.accepted) return {model.exponent, model.uncertainty, ExponentMethod::model, mean_periods};
    if (local_maps.accepted()) return {local_maps.exponent, local_maps.uncertainty, ExponentMethod::local_maps, mean_periods};
    return {divergence.exponent, divergence.uncertainty, ExponentMethod::divergence, mean_periods};
}

std::optional<Verdict> settled_stage(bool settled, const std::string& evidence) {
    if (!settled) return std::nullopt;
    return Verdict{Label::fixedpoint, Rule::settled, evidence};
}

std::optional<Verdict> line_stage(double sharp_share, int independent, const Thresholds& th, bool columns) {
    if (!(sharp_share >= th.line_share)) return std::nullopt;
    const std::string percent = std::to_string(static_cast<int>(100 * sharp_share));
    return Verdict{independent >= 2 ? Label::quasiperiodic : Label::periodic, Rule::lines,
                   (columns ? "every column has at least " + percent + " % of its power" : percent + " % of the power") +
                       " in sharp spectral lines, " + std::to_string(independent) + " independent frequenc" +
                       (independent == 1 ? "y" : "ies")};
}

bool lines_overruled(const ExponentChoice& e, const LyapunovResult& divergence, double period) {
    if (e.method == ExponentMethod::divergence) return false;
    return positive_beyond_error(e.value, e.uncertainty) && e.value * period >= kMinExponentPerPeriod &&
           exponent_unresolved(e, divergence).empty();
}

std::optional<Verdict> contested_lines_stage(const Verdict& lines, const JacobianExponent& local_maps, double period) {
    if (local_maps.status != JacobianExponent::Status::span_dependent) return std::nullopt;
    const double a = local_maps.at_lag.exponents[0], b = local_maps.at_half_lag.exponents[0];
    if (!(std::min(a, b) * period >= kMinExponentPerPeriod)) return std::nullopt;
    char values[160];
    std::snprintf(values, sizeof values, "%.3g and %.3g per time unit over %zu and %zu samples", a, b, local_maps.at_lag.span,
                  local_maps.at_half_lag.span);
    return Verdict{Label::undetermined, Rule::contested_lines,
                   lines.reason + ", but the local maps find a positive exponent above the flow's zero one (" + values +
                       "), its value not resolved (the spans disagree): phase-coherent chaos or a regular orbit, not decided"};
}

std::string lines_overruled_reason(double sharp_share, ExponentMethod method, bool columns) {
    return std::string(columns ? "; every column has at least " : "; ") + std::to_string(static_cast<int>(100 * sharp_share)) +
           (columns ? " % of its power" : " % of the power") + " in sharp lines, overruled by the resolved positive exponent (" +
           to_string(method) + "): phase-coherent chaos";
}

Verdict broadband_stage(const Determinism& d, double line_share, const ExponentChoice& e, const LyapunovResult& divergence) {
    const bool positive = positive_beyond_error(e.value, e.uncertainty);
    if (!d.deterministic) {
        char percent[32], periods[32];
        std::snprintf(percent, sizeof percent, "%.2g", 100 * d.data_error);
        std::snprintf(periods, sizeof periods, "%.3g", e.mean_periods);
        if (d.data_error < kNoiseMinError)
            return {Label::undetermined, Rule::smooth,
                    std::string("not noise: predicted to ") + percent + " % of its variance, as its linear stochastic surrogates are (" +
                        d.errors + "): a smooth signal, its spectral lines not resolved in " + periods +
                        " mean periods; neither noise nor chaos shown (observe a longer series)"};
        if (d.noise_level < kSmoothNoiseLevel && e.mean_periods < kMinMeanPeriods) {
            char level[32];
            std::snprintf(level, sizeof level, "%.2g", 100 * d.noise_level);
            return {Label::undetermined, Rule::smooth,
                    std::string("not shown to be noise: no better predicted than its linear stochastic surrogates (") + d.errors +
                        "), but smooth (measurement noise " + level + " % of its spread) and " + periods +
                        " mean periods long: too few recurrences for the test to tell a deterministic signal from noise (at least " +
                        std::to_string(static_cast<int>(kMinMeanPeriods)) + " needed; observe a longer series)"};
        }
        return {Label::noise, Rule::surrogates, "not distinguishable from linear stochastic surrogates (" + d.errors + ")"};
    }
    if (positive) {
        // Chaos is shown by a resolved positive exponent only: broadband, predictable and a
        // positive slope are also what a short quasiperiodic or periodic record, or a chirp, give.
        if (const std::string why = exponent_unresolved(e, divergence); !why.empty())
            return {Label::undetermined, Rule::unresolved,
                    "chaos not shown: broadband and deterministic (" + d.errors + ") with a positive exponent, but its value is " +
                        why};
        return {Label::chaotic, Rule::chaotic, "broadband, deterministic (" + d.errors + "), positive exponent, resolved"};
    }
    // Split evidence: broadband yet deterministic, but the exponent is not positive beyond its
    // error. Neither chaos nor a regular motion is shown: no label is forced.
    return {Label::undetermined, Rule::split,
            "split evidence: broadband (" + std::to_string(static_cast<int>(100 * line_share)) + " % in lines) and deterministic (" +
                d.errors + "), but the exponent " + num(e.value) + " +- " + num(e.uncertainty) + " is not positive beyond its error"};
}

Verdict stationarity_stage(Verdict v, const Stationarity& s, const std::string& whose) {
    const bool deterministic = v.rule == Rule::chaotic || v.rule == Rule::unresolved || v.rule == Rule::split;
    if (!deterministic || !s.tested || s.stationary) return v;
    return {Label::undetermined, Rule::non_stationary,
            "chaos not shown: " + whose + s.note + " (a chirp, a drifting frequency or a changing amplitude is no attractor; " +
                "observe a stationary stretch)"};
}

Verdict revisit_noise(Verdict v, const NoiseRevisit& c) {
    if (v.label != Label::noise) return v;
    const std::string surrogates = std::to_string(c.surrogates);
    if (c.weak && c.weak->below_all)
        // One coordinate of a high-dimensional flow beats its surrogates only a little, but
        // consistently: then say so instead of "noise".
        return {Label::undetermined, Rule::weak_determinism,
                "weak determinism: the prediction error is below every one of " + surrogates +
                    " surrogates in all four short embeddings (ratio " + num(c.weak->ratio_min) + " to " + num(c.weak->ratio_max) +
                    "), but not by the margin " + num(c.margin) +
                    " in the chosen embedding: possibly high-dimensional chaos seen in one coordinate (observe several: --columns)"};
    if (c.asymmetry && c.asymmetry->significant) {
        // Not predictable, but not time-reversible either: not a linear Gaussian process
        // however transformed, so not the noise the surrogates stand for.
        const TimeAsymmetry& a = *c.asymmetry;
        return {Label::undetermined, Rule::time_irreversible,
                "time-irreversible: " + c.whose + "Q(" + std::to_string(a.tau) + ") = " + num(a.q) + " of the ranks, " + num(a.z) +
                    " standard deviations from " + surrogates + " time-reversible surrogates, yet no better predicted than they are (" +
                    c.errors + "): high-dimensional chaos not fully observed (observe more coordinates: --columns), or noise that is "
                               "not Gaussian (a linear process driven by skewed noise)"};
    }
    return v;
}

std::string exponent_unresolved(const ExponentChoice& e, const LyapunovResult& divergence) {
    if (e.method == ExponentMethod::model) return {};
    if (e.mean_periods < kMinMeanPeriods) {
        char b[200];
        std::snprintf(b, sizeof b, "not resolved: the series holds %.3g mean periods (at least %.0f needed); observe a longer series",
                      e.mean_periods, kMinMeanPeriods);
        return b;
    }
    if (e.method != ExponentMethod::divergence) return {};
    const std::string why = unresolved_reason(divergence);
    return why.empty() ? why : why + "; observe more coordinates or a longer series";
}

ExponentStatus exponent_status(Rule rule, int independent, const ExponentChoice& e, const LyapunovResult& divergence) {
    switch (rule) {
        case Rule::chaotic:
        case Rule::unresolved: {
            std::string why = exponent_unresolved(e, divergence);
            return {why.empty() ? ExponentUse::measured : ExponentUse::not_resolved, why};
        }
        case Rule::non_stationary:
            return {ExponentUse::not_applicable, "undetermined: the series is not stationary, no attractor's exponent to measure"};
        case Rule::settled: return {ExponentUse::not_applicable, "fixed point"};
        case Rule::lines:
            return {ExponentUse::not_applicable,
                    independent >= 2 ? "line spectrum, " + std::to_string(independent) + " independent frequencies" : "line spectrum"};
        case Rule::surrogates: return {ExponentUse::not_applicable, "noise: no deterministic divergence to measure"};
        case Rule::smooth:
            return {ExponentUse::not_applicable, "undetermined: a smooth signal, too short for its lines or the noise test to decide; no exponent to measure"};
        case Rule::weak_determinism:
            return {ExponentUse::not_applicable, "undetermined: weakly deterministic, and no exponent is resolved in one coordinate"};
        case Rule::time_irreversible:
            return {ExponentUse::not_applicable, "undetermined: time-irreversible but not predictable, no exponent to measure"};
        case Rule::split: return {ExponentUse::not_applicable, "undetermined: the exponent is not positive beyond its error"};
        case Rule::contested_lines:
            return {ExponentUse::not_applicable, "undetermined: sharp lines against a positive local-map exponent whose value is not resolved"};
    }
    return {};
}

}  // namespace snake::cls
