#include "classify/labels/classify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace snake::cls {

double value_range(const std::vector<double>& x, std::size_t from, std::size_t to) {
    const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
    return *hi - *lo;
}

namespace {

/// A noise reduction that leaves more than this share of the level it found: what it found
/// was mostly the signal's own structure (Roessler at 10 and 20 samples per period: 0.86 and
/// 0.99 of it left; Lorenz x with 5 % noise: 0.35).
constexpr double kSignalNotNoise = 0.5;

/// The local maps of a flow's series x (lag >= 2; dimension: the false-neighbour one of the
/// series the divergence used). Never of a noisy series: the maps are fitted to the neighbours'
/// offsets, and what the reduction leaves of the noise biases them (Lorenz x with 10 % noise,
/// seed 4: 1.285 for 0.90 with a zero exponent that passed). Where the reduction found "noise"
/// it could not take away (more than half of the level left), that was mostly the signal's own
/// structure (Roessler at 10-20 samples per period reads 9 % and 1.7 %), and its reduced copy
/// needs more delays, whose maps have spurious exponents: the series as given then, in its own
/// false-neighbour dimension.
JacobianExponent flow_local_maps(const std::vector<double>& x, const NoiseReduction& nr, double dt, std::size_t lag,
                                 std::size_t dimension) {
    char b[200];
    if (nr.passes == 0) return local_maps_exponent(x, dt, lag, dimension);
    if (nr.after.relative <= kSignalNotNoise * nr.before.relative) {
        JacobianExponent r;
        std::snprintf(b, sizeof b,
                      "not tried: measurement noise (the reduction took it from %.3g to %.3g of the spread; the rest would bias "
                      "the local fits)",
                      nr.before.relative, nr.after.relative);
        r.note = b;
        return r;
    }
    const std::vector<double> given(x.begin(), x.begin() + static_cast<long>(nr.series.size()));
    JacobianExponent r = local_maps_exponent(given, dt, lag, choose_dimension(given, lag, lag));
    r.as_given = true;
    std::snprintf(b, sizeof b,
                  "; of the series as given (the noise reduction left %.0f %% of the level %.3g it found: mostly the signal's "
                  "own structure)",
                  100 * nr.after.relative / nr.before.relative, nr.before.relative);
    r.note += b;
    return r;
}

}  // namespace

namespace {

// The stages of classify_series, in its order; each fills its part of the evidence.

/// The series centred and scaled to unit spread (the range in two steps, so that values near
/// the limits of double neither overflow nor underflow): the label does not depend on the
/// data's units. Throws for what classify_series refuses.
std::vector<double> scaled_series(const std::vector<double>& raw, double dt) {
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
    if (value_range(x, 0, x.size()) == 0) throw std::invalid_argument("the series is constant");
    return x;
}

/// The embedding and the exponents (evidence for every label but a fixed point): the noise
/// reduction, the divergence, the global model for a map (lag 1: its delay vector is its
/// state; a flow seen in one coordinate is not), the local maps for a flow (its finite
/// separations' divergence bends early where they grow slowly against the attractor's folds).
struct SeriesExponents {
    LyapunovOptions options;
    NoiseReduction noise;
    std::size_t model_m = 1;   ///< the model's embedding dimension
    std::size_t period = 0;    ///< the mean period (samples)
    ExponentChoice exponent;
};
SeriesExponents series_exponents(const std::vector<double>& x, double dt, Evidence& ev) {
    SeriesExponents out;
    out.options.lag = ev.lag;
    out.noise = reduce_noise(x, ev.lag);
    ev.noise = out.noise.before;
    ev.noise_method = out.noise.method;
    ev.lyapunov = largest_lyapunov(out.noise.series, dt, out.options);
    ev.dimension = ev.lyapunov.dimension;
    ev.theiler = ev.lyapunov.theiler;
    if (ev.lyapunov.status == LyapunovResult::Status::too_few_points)
        throw std::invalid_argument("too few points for the chosen embedding: " + ev.lyapunov.note);
    out.model_m = std::max<std::size_t>(ev.dimension, 1);
    if (ev.lag == 1) ev.model = model_exponent(states_of_embedding(embed(x, out.model_m, 1)), dt, false);
    else ev.model.note = "not tried: a flow seen in one coordinate (its delay vector is not a state to model)";
    if (ev.lag > 1) ev.local_maps = flow_local_maps(x, out.noise, dt, ev.lag, ev.dimension);
    else ev.local_maps.note = "not tried: lag 1 (the delay vector is modelled as a map's state: the model above)";
    out.period = mean_period(x);
    out.exponent =
        choose_exponent(ev.model, ev.local_maps, ev.lyapunov, static_cast<double>(x.size()) / static_cast<double>(out.period));
    return out;
}

/// The noise guard: the locally constant predictor against the surrogates (one set for every
/// statistic), and an accepted model's error against the same surrogates'.
Determinism series_noise_guard(const SurrogateSet& set, double dt, const Thresholds& th, std::size_t model_m, Evidence& ev) {
    ev.surrogates = surrogate_test(set, std::max<std::size_t>(ev.dimension, 2), ev.lag, ev.lag, ev.theiler);
    ev.surrogates_run = true;
    Determinism d;
    d.deterministic = ev.surrogates.data_error < th.surrogate_margin * ev.surrogates.surrogate_min;
    d.errors = "prediction error " + std::to_string(ev.surrogates.data_error) + " vs >= " +
               std::to_string(ev.surrogates.surrogate_min) + " for surrogates";
    d.data_error = ev.surrogates.data_error;
    if (ev.noise.estimated) d.noise_level = ev.noise.relative;
    if (ev.model.accepted) {
        ev.model_guard = true;
        const auto error = [&](const std::vector<double>& y) {
            return fit_model(states_of_embedding(embed(y, model_m, 1)), dt, false, ev.model.fit.degree).error;
        };
        ev.model_error = error(set.head);
        ev.model_surrogate_min = 1e300;
        for (const std::vector<double>& s : set.series) ev.model_surrogate_min = std::min(ev.model_surrogate_min, error(s));
        d.deterministic = d.deterministic || ev.model_error < th.surrogate_margin * ev.model_surrogate_min;
        d.errors += "; model error " + std::to_string(ev.model_error) + " vs >= " + std::to_string(ev.model_surrogate_min);
    }
    return d;
}

/// Still noise: one coordinate of a high-dimensional flow beats its surrogates only a little,
/// but consistently (an oversampled flow); not predictable, but not time-reversible either.
Verdict revisit_series_noise(const Verdict& v, const SurrogateSet& set, const Thresholds& th, const Determinism& d, Evidence& ev) {
    NoiseRevisit checks;
    checks.surrogates = ev.surrogates.surrogates;
    checks.margin = th.surrogate_margin;
    checks.errors = d.errors;
    if (ev.lag > 1) {
        ev.weak = weak_determinism(set, ev.lag);
        ev.weak_run = true;
        checks.weak = &ev.weak;
    }
    if (!ev.weak.below_all) {
        ev.asymmetry = time_asymmetry(set, ev.lag);
        ev.asymmetry_run = true;
        checks.asymmetry = &ev.asymmetry;
    }
    return revisit_noise(v, checks);
}

}  // namespace

Evidence classify_series(const std::vector<double>& raw, double dt, const Thresholds& th) {
    const std::vector<double> x = scaled_series(raw, dt);
    Evidence ev;
    ev.n = x.size();
    ev.dt = dt;
    ev.tail_spread = value_range(x, 3 * x.size() / 4, x.size()) / value_range(x, 0, x.size());
    ev.lag = choose_lag(x);
    ev.spectrum = line_spectrum(x, dt);
    ev.zero_one = zero_one_test(x, ev.lag);
    if (auto v = settled_stage(ev.tail_spread < th.fixedpoint_tail,
                               "the last quarter varies by " + std::to_string(ev.tail_spread) + " of the total spread"))
        return record(ev, *v);
    SeriesExponents ex = series_exponents(x, dt, ev);
    record(ev, ex.exponent);
    // (an exactly repeating series has no neighbours at a non-zero distance: no exponent)
    // a line spectrum: the power in sharp lines (a broad line, narrow-band chaos such as
    // Roessler's phase-coherent band, is no line at the series' full resolution)
    const std::optional<Verdict> lines = line_stage(ev.spectrum.sharp_share, ev.spectrum.independent, th, false);
    ev.lines_overruled = lines && lines_overruled(ex.exponent, ev.lyapunov, static_cast<double>(ex.period) * dt);
    if (lines && !ev.lines_overruled) {
        if (auto contested = contested_lines_stage(*lines, ev.local_maps, static_cast<double>(ex.period) * dt))
            return record(ev, *contested);
        return record(ev, *lines);
    }
    ev.stationarity = stationarity_test(x, ex.period, dt);
    const SurrogateSet set = surrogate_set(x);  // one set for every statistic below
    const Determinism d = series_noise_guard(set, dt, th, ex.model_m, ev);
    Verdict v = broadband_stage(d, ev.spectrum.line_share, ex.exponent, ev.lyapunov);
    // a chaotic label's exponent from the divergence: the same slope with two delays more?
    if (v.label == Label::chaotic && ex.exponent.method == ExponentMethod::divergence && ev.lyapunov.resolved()) {
        check_dimension(ev.lyapunov, ex.noise.series, dt, ex.options);
        // where it depends on the embedding: a plateau a few delays up, if there is one
        if (!ev.lyapunov.resolved() && plateau_dimension(ev.lyapunov, ex.noise.series, dt, ex.options)) {
            ex.exponent = choose_exponent(ev.model, ev.local_maps, ev.lyapunov, ex.exponent.mean_periods);
            record(ev, ex.exponent);
        }
        v = broadband_stage(d, ev.spectrum.line_share, ex.exponent, ev.lyapunov);  // the check may unresolve it
    }
    v = stationarity_stage(v, ev.stationarity);
    if (ev.lines_overruled) v.reason += lines_overruled_reason(ev.spectrum.sharp_share, ex.exponent.method, false);
    if (v.label == Label::noise) v = revisit_series_noise(v, set, th, d, ev);
    return record(ev, v);
}

ExponentStatus exponent_status(const Evidence& e) {
    return exponent_status(e.rule, e.spectrum.independent, exponent_choice(e), e.lyapunov);
}

std::string lyapunov_not_applicable(const Evidence& e) { return exponent_status(e).why; }

}  // namespace snake::cls
