#include "classify/labels/evidence_report.hpp"

#include "base/format.hpp"
#include "base/json.hpp"

#include <cmath>
#include <sstream>

namespace snake::cls {

namespace {

/// A text line "name          words..." wrapped at word boundaries to `width` columns, the
/// continuation lines indented under the words (the 14 columns of the names): the local maps'
/// and the stationarity test's notes run to 400 characters (their JSON has them whole).
std::string wrapped(const std::string& line, std::size_t width = 100) {
    constexpr std::size_t kIndent = 14;
    if (line.size() <= width) return line + "\n";
    std::string out, rest = line;
    while (rest.size() > width) {
        std::size_t cut = rest.rfind(' ', width);
        if (cut == std::string::npos || cut <= kIndent) cut = rest.find(' ', width);
        if (cut == std::string::npos) break;
        out += rest.substr(0, cut) + "\n";
        rest = std::string(kIndent, ' ') + rest.substr(cut + 1);
    }
    return out + rest + "\n";
}

/// The exponent's JSON fields (chaotic: the value; else null with the reason and the
/// computed values under diagnostic names) and the model's, for either kind of evidence.
template <class Ev>
void exponent_json(JsonObject& t, const Ev& ev, const ExponentStatus& status) {
    if (status.use == ExponentUse::measured) {
        t.add("lyapunov", ev.exponent).add("lyapunov_uncertainty", ev.uncertainty)
            .add("lyapunov_method", to_string(ev.exponent_method)).add("lyapunov_divergence", ev.lyapunov.exponent)
            .add("lyapunov_kantz", ev.lyapunov.kantz_exponent).add("lyapunov_note", Json::null());
    } else {
        t.add("lyapunov", Json::null()).add("lyapunov_uncertainty", Json::null()).add("lyapunov_method", Json::null())
            .add("lyapunov_divergence", Json::null()).add("lyapunov_kantz", Json::null())
            .add("lyapunov_note", status.use == ExponentUse::not_resolved ? status.why : "not applicable: " + status.why)
            .add("diagnostic_divergence_fit", ev.lyapunov.exponent)
            .add("diagnostic_divergence_fit_uncertainty", ev.lyapunov.uncertainty)
            .add("diagnostic_model_exponent", json_if(ev.model.accepted, ev.model.exponent));
    }
    // e-folds from the nearest neighbours up to unrelated pairs (resolved from ln 10)
    t.add("mean_periods", ev.mean_periods)
        .add("divergence_range", json_if(ev.lyapunov.ok, ev.lyapunov.range))
        .add("divergence_resolved", ev.lyapunov.resolved())
        .add("divergence_check_exponent", ev.lyapunov.check_exponent)
        .add("divergence_check_dimension", json_if(ev.lyapunov.check_dimension != 0, ev.lyapunov.check_dimension))
        .add("divergence_plateau_from", json_if(ev.lyapunov.plateau_from != 0, ev.lyapunov.plateau_from));
    const JacobianExponent& lm = ev.local_maps;
    t.add("local_maps", JsonObject()
                            .add("accepted", lm.accepted())
                            .add("exponent", lm.exponent)
                            .add("uncertainty", lm.uncertainty)
                            .add("spectrum", lm.at_lag.exponents)
                            .add("spectrum_half_lag", lm.at_half_lag.exponents)
                            .add("dimension", lm.dimension)
                            .add("span", lm.at_lag.span)
                            .add("maps", lm.at_lag.maps)
                            .add("neighbours", lm.at_lag.neighbours)
                            .add("as_given", lm.as_given)
                            .add("note", lm.note));
    const auto& m = ev.model;
    t.add("model", JsonObject()
                       .add("accepted", m.accepted)
                       .add("kind", m.flow ? "flow" : "map")
                       .add("degree", m.fit.degree)
                       .add("terms", m.fit.terms)
                       .add("error", m.fit.error)
                       .add("linear_error", m.linear_error)
                       .add("relations", m.relations.weights.size())
                       .add("departures", m.relations.departures)
                       .add("note", m.note)
                       .add("surrogate_test", ev.model_guard)
                       .add("data_error", json_if(ev.model_guard, ev.model_error))
                       .add("surrogate_min", json_if(ev.model_guard, ev.model_surrogate_min)));
}

/// "; model error A vs >= B" where the model's error was compared with the surrogates'.
template <class Ev>
std::string model_guard_text(const Ev& ev) {
    if (!ev.model_guard) return {};
    char b[96];
    std::snprintf(b, sizeof b, "; model error %.4g vs >= %.4g", ev.model_error, ev.model_surrogate_min);
    return b;
}

/// The stationarity test (broadband series); `column` for several columns (or -1).
JsonObject stationarity_json(const Stationarity& st, long column) {
    JsonObject o;
    o.add("tested", st.tested).add("stationary", st.stationary).add("segments", st.segments)
        .add("statistic", json_if(st.tested, st.statistic)).add("f", json_if(st.tested, st.f))
        .add("threshold", json_if(st.tested, st.threshold)).add("first", json_if(st.tested, st.first))
        .add("last", json_if(st.tested, st.last)).add("note", st.note);
    if (column >= 0) o.add("column", column);
    return o;
}

std::string stationarity_text(const Stationarity& st, const std::string& whose) {
    if (st.note.empty()) return {};  // not reached (a fixed point, a line spectrum)
    return wrapped("stationarity  " + whose + st.note);
}

/// The time-reversal asymmetry check (run for a series the prediction test calls noise).
JsonObject asymmetry_json(bool run, const TimeAsymmetry& a, bool columns) {
    JsonObject o;
    o.add("run", run).add("significant", a.significant).add("q", json_if(run, a.q)).add("z", json_if(run, a.z))
        .add("tau", json_if(run, a.tau));
    if (columns) o.add("column", json_if(run, a.column));
    return o;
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
    t += wrapped("local maps    " + ev.local_maps.note);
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
    // The keys every series report has, one column or several: series, columns, label, reason,
    // n, dt, the exponent's, k01, line_share, independent_frequencies, lines_overruled,
    // embedding, surrogates, stationarity, time_asymmetry (docs/classify.md).
    JsonObject t;
    t.add("series", name).add("columns", std::vector<std::string>{name}).add("label", to_string(ev.label))
        .add("reason", ev.reason).add("n", ev.n).add("dt", ev.dt);
    // The exponent only where it means something (chaotic); else null with the reason, and
    // the computed values only under the diagnostic names.
    exponent_json(t, ev, exponent_status(ev));
    std::vector<double> freqs, uncertainties;
    for (const auto& p : ev.spectrum.peaks) {
        freqs.push_back(p.freq);
        uncertainties.push_back(p.uncertainty);
    }
    t.add("k01", ev.zero_one.K).add("spectral_entropy", ev.spectrum.entropy).add("line_share", ev.spectrum.line_share)
        .add("independent_frequencies", ev.spectrum.independent).add("frequencies", freqs)
        .add("frequency_uncertainties", uncertainties).add("broad_lines", ev.spectrum.broad)
        .add("lines_overruled", ev.lines_overruled)
        .add("embedding", JsonObject().add("lag", ev.lag).add("dimension", ev.dimension).add("theiler", ev.theiler))
        .add("noise", JsonObject()
                          .add("estimated", ev.noise.estimated)
                          .add("level", json_if(ev.noise.estimated, ev.noise.level))
                          .add("relative", json_if(ev.noise.estimated, ev.noise.relative))
                          .add("difference_order", ev.noise.order)
                          .add("method", ev.noise_method))
        .add("surrogates", JsonObject()
                               .add("run", ev.surrogates_run)
                               .add("data_error", ev.surrogates.data_error)
                               .add("surrogate_min", ev.surrogates.surrogate_min)
                               .add("count", ev.surrogates.surrogates))
        .add("weak_determinism", JsonObject()
                                     .add("run", ev.weak_run)
                                     .add("below_all", ev.weak.below_all)
                                     .add("ratio_min", json_if(ev.weak_run, ev.weak.ratio_min))
                                     .add("ratio_max", json_if(ev.weak_run, ev.weak.ratio_max)))
        .add("stationarity", stationarity_json(ev.stationarity, -1))
        .add("time_asymmetry", asymmetry_json(ev.asymmetry_run, ev.asymmetry, false));
    return t.str() + "\n";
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
    std::string joined;
    for (const auto& n : names) joined += (joined.empty() ? "" : ", ") + n;
    JsonObject t;
    t.add("series", joined).add("columns", names).add("label", to_string(ev.label)).add("reason", ev.reason).add("n", ev.n)
        .add("dt", ev.dt);
    exponent_json(t, ev, exponent_status(ev));
    // k01 and line_share as one column's report has them: the median K, the least line share
    t.add("k01", ev.k01).add("k01_median", ev.k01).add("line_share", ev.line_share).add("least_line_share", ev.line_share)
        .add("independent_frequencies", ev.independent).add("lines_overruled", ev.lines_overruled)
        .add("embedding", JsonObject()
                              .add("kind", "mixed")
                              .add("lags", ev.lags)
                              .add("delays", ev.delays)
                              .add("dimension", ev.lyapunov.dimension)
                              .add("theiler", ev.theiler))
        .add("surrogates", JsonObject()
                               .add("run", ev.surrogates_run)
                               .add("kind", "multivariate IAAFT")
                               .add("statistic", !ev.predictor_run ? "model error" : "prediction error")
                               .add("data_error", ev.data_error)
                               .add("surrogate_min", ev.surrogate_min)
                               .add("horizon", ev.horizon)
                               .add("count", ev.surrogates))
        .add("stationarity", stationarity_json(ev.stationarity, static_cast<long>(ev.stationarity_column)))
        .add("time_asymmetry", asymmetry_json(ev.asymmetry_run, ev.asymmetry, true));
    return t.str() + "\n";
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
