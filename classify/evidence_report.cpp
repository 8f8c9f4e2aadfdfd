#include "classify/evidence_report.hpp"

#include "engine/base/format.hpp"

#include <cmath>
#include <sstream>

namespace snake::cls {

namespace {

/// The exponent's JSON fields (chaotic: the value; else null with the reason and the
/// computed values under diagnostic names) and the model's, for either kind of evidence.
template <class Ev>
std::string exponent_json(const Ev& ev, const ExponentStatus& status) {
    const auto J = json_number;
    std::string t;
    if (status.use == ExponentUse::measured) {
        t += strprintf(" \"lyapunov\": %s, \"lyapunov_uncertainty\": %s, \"lyapunov_method\": %s, \"lyapunov_divergence\": %s, "
                    "\"lyapunov_kantz\": %s, \"lyapunov_note\": null,\n",
                    J(ev.exponent).c_str(), J(ev.uncertainty).c_str(), json_string(to_string(ev.exponent_method)).c_str(),
                    J(ev.lyapunov.exponent).c_str(), J(ev.lyapunov.kantz_exponent).c_str());
    } else {
        t += strprintf(" \"lyapunov\": null, \"lyapunov_uncertainty\": null, \"lyapunov_method\": null, \"lyapunov_divergence\": null, "
                    "\"lyapunov_kantz\": null, \"lyapunov_note\": %s,\n"
                    " \"diagnostic_divergence_fit\": %s, \"diagnostic_divergence_fit_uncertainty\": %s, \"diagnostic_model_exponent\": %s,\n",
                    json_string(status.use == ExponentUse::not_resolved ? status.why : "not applicable: " + status.why).c_str(), J(ev.lyapunov.exponent).c_str(),
                    J(ev.lyapunov.uncertainty).c_str(), ev.model.accepted ? J(ev.model.exponent).c_str() : "null");
    }
    // e-folds from the nearest neighbours up to unrelated pairs (resolved from ln 10)
    t += strprintf(" \"mean_periods\": %s,", J(ev.mean_periods).c_str());
    t += strprintf(" \"divergence_range\": %s, \"divergence_resolved\": %s, \"divergence_check_exponent\": %s, "
                "\"divergence_check_dimension\": %s, \"divergence_plateau_from\": %s,\n",
                ev.lyapunov.ok ? J(ev.lyapunov.range).c_str() : "null", ev.lyapunov.resolved() ? "true" : "false",
                J(ev.lyapunov.check_exponent).c_str(),
                ev.lyapunov.check_dimension ? std::to_string(ev.lyapunov.check_dimension).c_str() : "null",
                ev.lyapunov.plateau_from ? std::to_string(ev.lyapunov.plateau_from).c_str() : "null");
    const JacobianExponent& lm = ev.local_maps;
    const auto spectrum = [&](const JacobianSpectrum& s) {
        std::string a = "[";
        for (std::size_t i = 0; i < s.exponents.size(); ++i) a += (i ? ", " : "") + J(s.exponents[i]);
        return a + "]";
    };
    t += strprintf(" \"local_maps\": {\"accepted\": %s, \"exponent\": %s, \"uncertainty\": %s, \"spectrum\": %s, "
                   "\"spectrum_half_lag\": %s, \"dimension\": %zu, \"span\": %zu, \"maps\": %zu, \"neighbours\": %zu, \"as_given\": %s, \"note\": %s},\n",
                   lm.accepted() ? "true" : "false", J(lm.exponent).c_str(), J(lm.uncertainty).c_str(), spectrum(lm.at_lag).c_str(),
                   spectrum(lm.at_half_lag).c_str(), lm.dimension, lm.at_lag.span, lm.at_lag.maps, lm.at_lag.neighbours, lm.as_given ? "true" : "false",
                   json_string(lm.note).c_str());
    const auto& m = ev.model;
    t += strprintf(" \"model\": {\"accepted\": %s, \"kind\": %s, \"degree\": %d, \"terms\": %zu, \"error\": %s, "
                "\"linear_error\": %s, \"note\": %s, \"surrogate_test\": %s, \"data_error\": %s, \"surrogate_min\": %s},\n",
                m.accepted ? "true" : "false", json_string(m.flow ? "flow" : "map").c_str(), m.fit.degree, m.fit.terms,
                J(m.fit.error).c_str(), J(m.linear_error).c_str(), json_string(m.note).c_str(), ev.model_guard ? "true" : "false",
                ev.model_guard ? J(ev.model_error).c_str() : "null", ev.model_guard ? J(ev.model_surrogate_min).c_str() : "null");
    return t;
}

/// "; model error A vs >= B" where the model's error was compared with the surrogates'.
template <class Ev>
std::string model_guard_text(const Ev& ev) {
    if (!ev.model_guard) return {};
    char b[96];
    std::snprintf(b, sizeof b, "; model error %.4g vs >= %.4g", ev.model_error, ev.model_surrogate_min);
    return b;
}

/// The stationarity test (broadband series), a JSON field; `column` for several columns (or -1).
std::string stationarity_json(const Stationarity& st, long column) {
    const auto J = json_number;
    std::string t = strprintf(" \"stationarity\": {\"tested\": %s, \"stationary\": %s, \"segments\": %d, \"statistic\": %s, "
                              "\"f\": %s, \"threshold\": %s, \"first\": %s, \"last\": %s, \"note\": %s",
                              st.tested ? "true" : "false", st.stationary ? "true" : "false", st.segments,
                              st.tested ? json_string(st.statistic).c_str() : "null", st.tested ? J(st.f).c_str() : "null",
                              st.tested ? J(st.threshold).c_str() : "null", st.tested ? J(st.first).c_str() : "null",
                              st.tested ? J(st.last).c_str() : "null", json_string(st.note).c_str());
    if (column >= 0) t += strprintf(", \"column\": %ld", column);
    return t + "},\n";
}

std::string stationarity_text(const Stationarity& st, const std::string& whose) {
    if (st.note.empty()) return {};  // not reached (a fixed point, a line spectrum)
    return "stationarity  " + whose + st.note + "\n";
}

/// The time-reversal asymmetry check (run for a series the prediction test calls noise), the
/// last JSON field.
std::string asymmetry_json(bool run, const TimeAsymmetry& a, bool columns) {
    const auto J = json_number;
    std::string t;
    t += strprintf(" \"time_asymmetry\": {\"run\": %s, \"significant\": %s, \"q\": %s, \"z\": %s, \"tau\": %s",
                run ? "true" : "false", a.significant ? "true" : "false", run ? J(a.q).c_str() : "null",
                run ? J(a.z).c_str() : "null", run ? std::to_string(a.tau).c_str() : "null");
    if (columns) t += strprintf(", \"column\": %s", run ? std::to_string(a.column).c_str() : "null");
    t += strprintf("}}\n");
    return t;
}

std::string asymmetry_text(bool run, const TimeAsymmetry& a, bool columns) {
    std::string t;
    if (!run) return t;
    t += strprintf("asymmetry     Q(%zu) = %.3f of the ranks%s, %.1f standard deviations from the surrogates'%s\n", a.tau, a.q,
                columns ? (" in column " + std::to_string(a.column)).c_str() : "", a.z,
                a.significant ? " (time-irreversible)" : "");
    return t;
}

/// The exponent's and the model's text lines.
template <class Ev>
std::string exponent_text(const Ev& ev, const ExponentStatus& status, const char* divergence_where) {
    const std::string& na = status.why;
    std::string t;
    if (status.use == ExponentUse::measured) {
        if (ev.exponent_method == ExponentMethod::model)
            t += strprintf("lyapunov      %.6g +- %.3g per time unit (the model's Jacobians; divergence%s: Rosenstein %.4g, Kantz %.4g)\n",
                        ev.exponent, ev.uncertainty, divergence_where, ev.lyapunov.exponent, ev.lyapunov.kantz_exponent);
        else if (ev.exponent_method == ExponentMethod::local_maps)
            t += strprintf("lyapunov      %.6g +- %.3g per time unit (local maps in %zu delay coordinates; divergence%s: Rosenstein %.4g, "
                           "Kantz %.4g)\n",
                           ev.exponent, ev.uncertainty, ev.local_maps.dimension, divergence_where, ev.lyapunov.exponent,
                           ev.lyapunov.kantz_exponent);
        else
            t += strprintf("lyapunov      %.6g +- %.3g per time unit (Rosenstein%s; Kantz %.6g; %zu coordinates, %.6g with %zu%s)\n",
                        ev.exponent, ev.uncertainty, divergence_where, ev.lyapunov.kantz_exponent, ev.lyapunov.dimension,
                        ev.lyapunov.check_exponent, ev.lyapunov.check_dimension,
                        ev.lyapunov.plateau_from
                            ? strprintf("; a plateau of three dimensions above the chosen %zu", ev.lyapunov.plateau_from).c_str()
                            : "");
    } else {
        t += strprintf("lyapunov      n/a (%s)\n", na.c_str());
        t += strprintf("diagnostic    divergence-curve fit %.4g +- %.3g per time unit", ev.lyapunov.exponent, ev.lyapunov.uncertainty);
        if (ev.lyapunov.ok) t += strprintf(" (nearest neighbours %.3g times closer than unrelated points)", std::exp(ev.lyapunov.range));
        if (ev.model.accepted) t += strprintf(", model %.4g +- %.3g", ev.model.exponent, ev.model.uncertainty);
        if (ev.local_maps.accepted()) t += strprintf(", local maps %.4g +- %.3g", ev.local_maps.exponent, ev.local_maps.uncertainty);
        t += strprintf(" (no exponent: see above)\n");
    }
    t += strprintf("model         %s%s\n", ev.model.accepted ? "" : "none: ", ev.model.note.c_str());
    t += strprintf("local maps    %s\n", ev.local_maps.note.c_str());
    return t;
}

std::string frequencies_text(const SpectralSummary& s) {
    std::string freqs;
    for (const auto& p : s.peaks) {
        freqs += strprintf("%s%.6g%s%s", freqs.empty() ? "" : ", ", p.freq,
                           p.harmonic_of >= 0 && p.harmonic > 1 ? ("(h" + std::to_string(p.harmonic) + ")").c_str() : "",
                           p.broad ? "(broad)" : "");
        if (freqs.size() > 120) break;
    }
    return freqs;
}

std::string list(const std::vector<std::size_t>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
    return s;
}

}  // namespace

std::string to_json(const Evidence& ev, const std::string& name) {
    const auto J = json_number;
    std::string t = strprintf("{\"series\": %s, \"label\": %s, \"reason\": %s, \"n\": %zu, \"dt\": %s,\n",
                              json_string(name).c_str(), json_string(to_string(ev.label)).c_str(), json_string(ev.reason).c_str(),
                              ev.n, J(ev.dt).c_str());
    // The exponent only where it means something (chaotic); else null with the reason, and
    // the computed values only under the diagnostic names.
    t += exponent_json(ev, exponent_status(ev));
    t += strprintf(" \"k01\": %s, \"spectral_entropy\": %s, \"line_share\": %s, \"independent_frequencies\": %d,\n",
                   J(ev.zero_one.K).c_str(), J(ev.spectrum.entropy).c_str(), J(ev.spectrum.line_share).c_str(),
                   ev.spectrum.independent);
    t += " \"frequencies\": [";
    for (std::size_t i = 0; i < ev.spectrum.peaks.size(); ++i) t += (i ? ", " : "") + J(ev.spectrum.peaks[i].freq);
    t += "], \"frequency_uncertainties\": [";
    for (std::size_t i = 0; i < ev.spectrum.peaks.size(); ++i) t += (i ? ", " : "") + J(ev.spectrum.peaks[i].uncertainty);
    t += "], \"broad_lines\": " + std::to_string(ev.spectrum.broad);
    t += std::string(", \"lines_overruled\": ") + (ev.lines_overruled ? "true" : "false");
    t += strprintf(",\n \"embedding\": {\"lag\": %zu, \"dimension\": %zu, \"theiler\": %zu},\n", ev.lag, ev.dimension,
                   ev.theiler);
    t += strprintf(" \"noise\": {\"estimated\": %s, \"level\": %s, \"relative\": %s, \"difference_order\": %d, "
                   "\"method\": %s},\n",
                   ev.noise.estimated ? "true" : "false", ev.noise.estimated ? J(ev.noise.level).c_str() : "null",
                   ev.noise.estimated ? J(ev.noise.relative).c_str() : "null", ev.noise.order,
                   json_string(ev.noise_method).c_str());
    t += strprintf(" \"surrogates\": {\"run\": %s, \"data_error\": %s, \"surrogate_min\": %s, \"count\": %d},\n",
                   ev.surrogates_run ? "true" : "false", J(ev.surrogates.data_error).c_str(),
                   J(ev.surrogates.surrogate_min).c_str(), ev.surrogates.surrogates);
    t += strprintf(" \"weak_determinism\": {\"run\": %s, \"below_all\": %s, \"ratio_min\": %s, \"ratio_max\": %s},\n",
                   ev.weak_run ? "true" : "false", ev.weak.below_all ? "true" : "false",
                   ev.weak_run ? J(ev.weak.ratio_min).c_str() : "null", ev.weak_run ? J(ev.weak.ratio_max).c_str() : "null");
    t += stationarity_json(ev.stationarity, -1);
    return t + asymmetry_json(ev.asymmetry_run, ev.asymmetry, false);
}

std::string to_text(const Evidence& ev, const std::string& name) {
    const std::string freqs = frequencies_text(ev.spectrum);
    std::string t = strprintf("series        %s (%zu points, dt = %g)\n", terminal_text(name).c_str(), ev.n, ev.dt);
    t += std::string("label         ") + to_string(ev.label) + "\nbecause       " + ev.reason + "\n";
    t += exponent_text(ev, exponent_status(ev), "");
    t += strprintf("0-1 test      K = %.3f (subsampled every %zu)\n", ev.zero_one.K, ev.zero_one.subsample);
    t += strprintf("spectrum      entropy %.3f, %.1f %% in lines; frequencies %s\n", ev.spectrum.entropy,
                   100 * ev.spectrum.line_share, freqs.empty() ? "(none)" : freqs.c_str());
    t += strprintf("embedding     lag %zu, dimension %zu, Theiler window %zu; the series holds %.4g mean periods\n", ev.lag,
                   ev.dimension, ev.theiler, ev.mean_periods);
    if (ev.noise.estimated)
        t += strprintf("noise         %.3g %% of the standard deviation (differences of order %d)\n", 100 * ev.noise.relative,
                       ev.noise.order);
    else
        t += "noise         not estimated (the series is not oversampled)\n";
    if (!ev.noise_method.empty()) t += "before fit    " + ev.noise_method + "\n";
    if (ev.surrogates_run)
        t += strprintf("surrogates    prediction error %.4g vs >= %.4g for %d IAAFT surrogates%s\n", ev.surrogates.data_error,
                       ev.surrogates.surrogate_min, ev.surrogates.surrogates, model_guard_text(ev).c_str());
    if (ev.weak_run)
        t += strprintf("weak check    short embeddings: error / best surrogate's %.3f to %.3f%s\n", ev.weak.ratio_min,
                       ev.weak.ratio_max, ev.weak.below_all ? " (below every surrogate in all four)" : "");
    t += stationarity_text(ev.stationarity, "");
    return t + asymmetry_text(ev.asymmetry_run, ev.asymmetry, false);
}

std::string to_json(const MultivariateEvidence& ev, const std::vector<std::string>& names) {
    const auto J = json_number;
    std::string jn;
    for (const auto& n : names) jn += (jn.empty() ? "" : ", ") + json_string(n);
    std::string t = strprintf("{\"columns\": [%s], \"label\": %s, \"reason\": %s, \"n\": %zu, \"dt\": %s,\n", jn.c_str(),
                              json_string(to_string(ev.label)).c_str(), json_string(ev.reason).c_str(), ev.n, J(ev.dt).c_str());
    t += exponent_json(ev, exponent_status(ev));
    t += strprintf(" \"k01_median\": %s, \"least_line_share\": %s, \"independent_frequencies\": %d, \"lines_overruled\": %s,\n",
                   J(ev.k01).c_str(), J(ev.line_share).c_str(), ev.independent, ev.lines_overruled ? "true" : "false");
    t += strprintf(" \"embedding\": {\"kind\": \"mixed\", \"lags\": [%s], \"delays\": [%s], \"dimension\": %zu, \"theiler\": %zu},\n",
                   list(ev.lags).c_str(), list(ev.delays).c_str(), ev.lyapunov.dimension, ev.theiler);
    t += strprintf(" \"surrogates\": {\"run\": %s, \"kind\": \"multivariate IAAFT\", \"statistic\": %s, \"data_error\": %s, "
                   "\"surrogate_min\": %s, \"horizon\": %zu, \"count\": %d},\n",
                   ev.surrogates_run ? "true" : "false", !ev.predictor_run ? "\"model error\"" : "\"prediction error\"",
                   J(ev.data_error).c_str(), J(ev.surrogate_min).c_str(), ev.horizon, ev.surrogates);
    t += stationarity_json(ev.stationarity, static_cast<long>(ev.stationarity_column));
    return t + asymmetry_json(ev.asymmetry_run, ev.asymmetry, true);
}

std::string to_text(const MultivariateEvidence& ev, const std::vector<std::string>& names) {
    std::string joined;
    for (const auto& n : names) joined += (joined.empty() ? "" : ", ") + n;
    std::string t = strprintf("series        %s (%zu columns, %zu points, dt = %g)\n", terminal_text(joined).c_str(),
                              names.size(), ev.n, ev.dt);
    t += std::string("label         ") + to_string(ev.label) + "\nbecause       " + ev.reason + "\n";
    t += exponent_text(ev, exponent_status(ev), " in the mixed embedding");
    t += strprintf("0-1 test      K = %.3f (median over the columns)\n", ev.k01);
    t += strprintf("spectrum      least line share %.1f %%; up to %d independent frequencies in a column\n", 100 * ev.line_share,
                   ev.independent);
    t += strprintf("embedding     mixed: lags %s, delays %s (%zu coordinates), Theiler window %zu; the columns hold %.4g mean periods "
                   "(median)\n",
                   list(ev.lags).c_str(), list(ev.delays).c_str(), ev.lyapunov.dimension, ev.theiler, ev.mean_periods);
    if (ev.surrogates_run && ev.model_guard)
        t += strprintf("surrogates    model error %.4g vs >= %.4g for %d multivariate IAAFT surrogates\n", ev.model_error,
                       ev.model_surrogate_min, ev.surrogates);
    if (ev.surrogates_run && ev.predictor_run)
        t += strprintf("surrogates    prediction error %.4g vs >= %.4g for %d multivariate IAAFT surrogates, %zu samples ahead\n",
                       ev.data_error, ev.surrogate_min, ev.surrogates, ev.horizon);
    t += stationarity_text(ev.stationarity, "column " + std::to_string(ev.stationarity_column) + ": ");
    return t + asymmetry_text(ev.asymmetry_run, ev.asymmetry, true);
}

std::string divergence_curves_csv(const Evidence& ev, const std::string& name) {
    // the divergence curves, for plotting: mean log distance against time
    std::string t = "# divergence curves of " + name + "; fit region: in_fit = 1; slope / dt = exponent\n"
                    "step,time,rosenstein,in_fit,kantz\n";
    const auto& r = ev.lyapunov.rosenstein;
    const auto& kz = ev.lyapunov.kantz;
    for (std::size_t i = 0; i < r.steps.size(); ++i) {
        std::ostringstream o;
        o << r.steps[i] << "," << r.steps[i] * ev.dt << "," << r.mean_log[i] << "," << (i >= r.fit_first && i <= r.fit_last)
          << ",";
        if (i < kz.mean_log.size()) o << kz.mean_log[i];
        t += o.str() + "\n";
    }
    return t;
}

}  // namespace snake::cls
