#include "classify/classify.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace snake::cls {

double value_range(const std::vector<double>& x, std::size_t from, std::size_t to) {
    const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
    return *hi - *lo;
}

Evidence classify_series(const std::vector<double>& raw, double dt, const Thresholds& th) {
    // Scale-free: the series is centred and scaled to unit spread first (with the range
    // computed in two steps so that values near the limits of double neither overflow nor
    // underflow), so the label does not depend on the units of the data.
    if (raw.size() < 200) throw std::invalid_argument("too few points: " + std::to_string(raw.size()) + " (need at least 200)");
    for (std::size_t i = 0; i < raw.size(); ++i)
        if (!std::isfinite(raw[i])) throw std::invalid_argument("value " + std::to_string(i) + " is not finite (NaN or Inf)");
    const auto [lo_it, hi_it] = std::minmax_element(raw.begin(), raw.end());
    const double low = *lo_it, high = *hi_it;
    const double mid = low / 2 + high / 2, half = high / 2 - low / 2;
    if (!(half > 0)) throw std::invalid_argument("the series is constant");
    std::vector<double> x(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) x[i] = (raw[i] / 2 - mid / 2) / (half / 2);
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("the time step must be > 0");
    const double total = value_range(x, 0, x.size());
    if (total == 0) throw std::invalid_argument("the series is constant");
    Evidence ev;
    ev.n = x.size();
    ev.dt = dt;
    ev.tail_spread = value_range(x, 3 * x.size() / 4, x.size()) / total;
    ev.lag = choose_lag(x);
    ev.spectrum = line_spectrum(x, dt);
    ev.zero_one = zero_one_test(x, ev.lag);
    if (ev.tail_spread < th.fixedpoint_tail) {
        ev.label = Label::fixedpoint;
        ev.reason = "the last quarter varies by " + std::to_string(ev.tail_spread) + " of the total spread";
        return ev;
    }
    // embedding and exponent (evidence for every other label)
    LyapunovOptions lo;
    lo.lag = ev.lag;
    const NoiseReduction nr = reduce_noise(x, ev.lag);
    ev.noise = nr.before;
    ev.noise_method = nr.method;
    ev.lyapunov = largest_lyapunov(nr.series, dt, lo);
    ev.dimension = ev.lyapunov.dimension;
    ev.theiler = ev.lyapunov.theiler;
    if (ev.lyapunov.status == LyapunovResult::Status::too_few_points)
        throw std::invalid_argument("too few points for the chosen embedding: " + ev.lyapunov.note);
    // The global model: tried for a map (lag 1), whose delay vector is its state; a flow seen
    // in one coordinate is not (its delay coordinates' derivatives are not functions of the
    // delay vector).
    const std::size_t model_m = std::max<std::size_t>(ev.dimension, 1);
    if (ev.lag == 1) ev.model = model_exponent(states_of_embedding(embed(x, model_m, 1)), dt, false);
    else ev.model.note = "not tried: a flow seen in one coordinate (its delay vector is not a state to model)";
    choose_exponent(ev.model, ev.lyapunov, ev.exponent, ev.uncertainty, ev.exponent_method);
    // (an exactly repeating series has no neighbours at a non-zero distance: no exponent)
    // a line spectrum: the power in sharp lines (a broad line, narrow-band chaos such as
    // Roessler's phase-coherent band, is no line at the series' full resolution)
    if (ev.spectrum.sharp_share >= th.line_share) {
        ev.label = ev.spectrum.independent >= 2 ? Label::quasiperiodic : Label::periodic;
        ev.reason = std::to_string(static_cast<int>(100 * ev.spectrum.sharp_share)) + " % of the power in sharp spectral lines, " +
                    std::to_string(ev.spectrum.independent) + " independent frequenc" +
                    (ev.spectrum.independent == 1 ? "y" : "ies");
        return ev;
    }
    const SurrogateSet set = surrogate_set(x);  // one set for every statistic below
    ev.surrogates = surrogate_test(set, std::max<std::size_t>(ev.dimension, 2), ev.lag, ev.lag, ev.theiler);
    ev.surrogates_run = true;
    bool deterministic = ev.surrogates.data_error < th.surrogate_margin * ev.surrogates.surrogate_min;
    if (ev.model.accepted) {
        // the model's error against the same surrogates'
        ev.model_guard = true;
        const auto error = [&](const std::vector<double>& y) {
            return fit_model(states_of_embedding(embed(y, model_m, 1)), dt, false, ev.model.fit.degree).error;
        };
        ev.model_error = error(set.head);
        ev.model_surrogate_min = 1e300;
        for (const std::vector<double>& s : set.series) ev.model_surrogate_min = std::min(ev.model_surrogate_min, error(s));
        deterministic = deterministic || ev.model_error < th.surrogate_margin * ev.model_surrogate_min;
    }
    ev.label = broadband_label(deterministic, ev.exponent, ev.uncertainty);
    const std::string model_errors = ev.model_guard ? "; model error " + std::to_string(ev.model_error) + " vs >= " +
                                                          std::to_string(ev.model_surrogate_min)
                                                    : std::string();
    // a chaotic label's exponent from the divergence: the same slope with two delays more?
    if (ev.label == Label::chaotic && ev.exponent_method == "divergence" && ev.lyapunov.resolved())
        check_dimension(ev.lyapunov, nr.series, dt, lo);
    if (ev.label == Label::chaotic) {
        ev.reason = "broadband, deterministic (prediction error " + std::to_string(ev.surrogates.data_error) +
                    " vs >= " + std::to_string(ev.surrogates.surrogate_min) + " for surrogates" + model_errors +
                    "), positive exponent";
        if (const std::string why = exponent_unresolved(ev.exponent_method, ev.lyapunov); !why.empty())
            ev.reason += ", but its value is " + why;
    } else if (ev.label == Label::undetermined) {
        // Split evidence: broadband yet deterministic, but the exponent is not positive beyond
        // its error. Neither chaos nor a regular motion is shown: no label is forced.
        ev.reason = "split evidence: broadband (" + std::to_string(static_cast<int>(100 * ev.spectrum.line_share)) +
                    " % in lines) and deterministic (prediction error " + std::to_string(ev.surrogates.data_error) +
                    " vs >= " + std::to_string(ev.surrogates.surrogate_min) + " for surrogates" + model_errors + "), but the exponent " +
                    std::to_string(ev.exponent) + " +- " + std::to_string(ev.uncertainty) +
                    " is not positive beyond its error";
    } else {
        ev.reason = "not distinguishable from linear stochastic surrogates (prediction error " +
                    std::to_string(ev.surrogates.data_error) + " vs " + std::to_string(ev.surrogates.surrogate_min) + ")";
        // One coordinate of a high-dimensional flow beats its surrogates only a little, but
        // consistently: then say so instead of "noise".
        if (ev.lag > 1) {
            ev.weak = weak_determinism(set, ev.lag);
            ev.weak_run = true;
            if (ev.weak.below_all) {
                ev.label = Label::undetermined;
                ev.reason = "weak determinism: the prediction error is below every one of " +
                            std::to_string(ev.surrogates.surrogates) + " surrogates in all four short embeddings (ratio " +
                            std::to_string(ev.weak.ratio_min) + " to " + std::to_string(ev.weak.ratio_max) +
                            "), but not by the margin " + std::to_string(th.surrogate_margin) +
                            " in the chosen embedding: possibly high-dimensional chaos seen in one coordinate (observe several: --columns)";
            }
        }
        // Not predictable, but not time-reversible either: not a linear Gaussian process
        // however transformed, so not the noise the surrogates stand for.
        if (ev.label == Label::noise) {
            ev.asymmetry = time_asymmetry(set, ev.lag);
            ev.asymmetry_run = true;
            if (ev.asymmetry.significant) {
                ev.label = Label::undetermined;
                ev.reason = "time-irreversible: Q(" + std::to_string(ev.asymmetry.tau) + ") = " + std::to_string(ev.asymmetry.q) +
                            " of the ranks, " + std::to_string(ev.asymmetry.z) + " standard deviations from " +
                            std::to_string(ev.surrogates.surrogates) +
                            " time-reversible surrogates, yet no better predicted than they are (prediction error " +
                            std::to_string(ev.surrogates.data_error) + " vs " + std::to_string(ev.surrogates.surrogate_min) +
                            "): high-dimensional chaos seen in one coordinate (observe several: --columns), or noise that is not "
                            "Gaussian (a linear process driven by skewed noise)";
            }
        }
    }
    return ev;
}

void choose_exponent(const ModelExponent& model, const LyapunovResult& divergence, double& exponent, double& uncertainty,
                     std::string& method) {
    exponent = model.accepted ? model.exponent : divergence.exponent;
    uncertainty = model.accepted ? model.uncertainty : divergence.uncertainty;
    method = model.accepted ? "model" : "divergence";
}

Label broadband_label(bool deterministic, double exponent, double uncertainty) {
    const bool positive = exponent > 0 && exponent > 2 * uncertainty;
    if (!deterministic) return Label::noise;
    return positive ? Label::chaotic : Label::undetermined;
}

std::string exponent_unresolved(const std::string& method, const LyapunovResult& divergence) {
    if (method != "divergence") return {};
    const std::string why = unresolved_reason(divergence);
    return why.empty() ? why : why + "; observe more coordinates or a longer series";
}

std::string lyapunov_not_applicable(const Evidence& e) {
    if (e.label == Label::chaotic) return exponent_unresolved(e.exponent_method, e.lyapunov);
    if (e.label == Label::fixedpoint) return "fixed point";
    if (e.label == Label::periodic) return "line spectrum";
    if (e.label == Label::quasiperiodic) return "line spectrum, " + std::to_string(e.spectrum.independent) + " independent frequencies";
    if (e.label == Label::noise) return "noise: no deterministic divergence to measure";
    if (e.label == Label::undetermined && e.weak.below_all)
        return "undetermined: weakly deterministic, and no exponent is resolved in one coordinate";
    if (e.label == Label::undetermined && e.asymmetry.significant)
        return "undetermined: time-irreversible but not predictable, no exponent to measure";
    if (e.label == Label::undetermined) return "undetermined: the exponent is not positive beyond its error";
    return to_string(e.label);
}

}  // namespace snake::cls
