// snakesweep series FILE.csv [--column NAME] [--dt DT] [--json]; also FILE.h5:/path/to/dataset.
// "Is this chaotic?" for anyone's time series: the label and its evidence.
#include "classify/classify.hpp"
#include "classify/multivariate.hpp"
#include "engine/base/format.hpp"
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/series_input.hpp"
#include "sweeps/sweep_file.hpp"
#include "sweeps/cli/commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace snake {

namespace {

struct SeriesArgs {
    cls::Thresholds th;
    std::string input, column, curve;
    std::vector<std::string> columns;  // several: a mixed embedding
    double dt = 0;
    double from = -1e300;  // time of the first sample to use
    bool json = false;
};

/// The sampling interval: `given` if set (> 0), else the median step of the time column, else 1.
double time_step(const std::vector<double>& t, double given) {
    if (given > 0) return given;
    if (t.size() < 2) return 1;
    std::vector<double> d;
    for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return d[d.size() / 2] > 0 ? d[d.size() / 2] : 1;
}

/// The first of n samples at or after time `from` (--from: a transient left out); without a
/// time column sample i is at i dt. 0 if --from was not given.
std::size_t first_sample(const std::vector<double>& t, std::size_t n, double dt, double from) {
    if (!(from > -1e299)) return 0;
    std::size_t first = 0;
    while (first < n && (t.empty() ? dt * static_cast<double>(first) : t[first]) < from) ++first;
    return first;
}

/// The exponent's JSON fields (chaotic: the value; else null with the reason and the
/// computed values under diagnostic names) and the model's, for either kind of evidence.
template <class Ev>
void print_exponent_json(const Ev& ev, const std::string& na) {
    const auto J = [](double v) { return std::isfinite(v) ? exact(v) : std::string("null"); };
    if (na.empty()) {
        std::printf(" \"lyapunov\": %s, \"lyapunov_uncertainty\": %s, \"lyapunov_method\": %s, \"lyapunov_divergence\": %s, "
                    "\"lyapunov_kantz\": %s, \"lyapunov_note\": null,\n",
                    J(ev.exponent).c_str(), J(ev.uncertainty).c_str(), json_string(ev.exponent_method).c_str(),
                    J(ev.lyapunov.exponent).c_str(), J(ev.lyapunov.kantz_exponent).c_str());
    } else {
        std::printf(" \"lyapunov\": null, \"lyapunov_uncertainty\": null, \"lyapunov_method\": null, \"lyapunov_divergence\": null, "
                    "\"lyapunov_kantz\": null, \"lyapunov_note\": %s,\n"
                    " \"diagnostic_divergence_fit\": %s, \"diagnostic_divergence_fit_uncertainty\": %s, \"diagnostic_model_exponent\": %s,\n",
                    json_string(na.rfind("not resolved", 0) == 0 ? na : "not applicable: " + na).c_str(), J(ev.lyapunov.exponent).c_str(),
                    J(ev.lyapunov.uncertainty).c_str(), ev.model.accepted ? J(ev.model.exponent).c_str() : "null");
    }
    // e-folds from the nearest neighbours up to unrelated pairs (resolved from ln 10)
    std::printf(" \"divergence_range\": %s, \"divergence_resolved\": %s, \"divergence_check_exponent\": %s, "
                "\"divergence_check_dimension\": %s,\n",
                ev.lyapunov.ok ? J(ev.lyapunov.range).c_str() : "null", ev.lyapunov.resolved() ? "true" : "false",
                J(ev.lyapunov.check_exponent).c_str(),
                ev.lyapunov.check_dimension ? std::to_string(ev.lyapunov.check_dimension).c_str() : "null");
    const auto& m = ev.model;
    std::printf(" \"model\": {\"accepted\": %s, \"kind\": %s, \"degree\": %d, \"terms\": %zu, \"error\": %s, "
                "\"linear_error\": %s, \"note\": %s, \"surrogate_test\": %s, \"data_error\": %s, \"surrogate_min\": %s},\n",
                m.accepted ? "true" : "false", json_string(m.flow ? "flow" : "map").c_str(), m.fit.degree, m.fit.terms,
                J(m.fit.error).c_str(), J(m.linear_error).c_str(), json_string(m.note).c_str(), ev.model_guard ? "true" : "false",
                ev.model_guard ? J(ev.model_error).c_str() : "null", ev.model_guard ? J(ev.model_surrogate_min).c_str() : "null");
}

/// "; model error A vs >= B" where the model's error was compared with the surrogates'.
template <class Ev>
std::string model_guard_text(const Ev& ev) {
    if (!ev.model_guard) return {};
    char b[96];
    std::snprintf(b, sizeof b, "; model error %.4g vs >= %.4g", ev.model_error, ev.model_surrogate_min);
    return b;
}

/// The time-reversal asymmetry check (run for a series the prediction test calls noise), the
/// last JSON field.
void print_asymmetry_json(bool run, const cls::TimeAsymmetry& a, bool columns) {
    const auto J = [](double v) { return std::isfinite(v) ? exact(v) : std::string("null"); };
    std::printf(" \"time_asymmetry\": {\"run\": %s, \"significant\": %s, \"q\": %s, \"z\": %s, \"tau\": %s",
                run ? "true" : "false", a.significant ? "true" : "false", run ? J(a.q).c_str() : "null",
                run ? J(a.z).c_str() : "null", run ? std::to_string(a.tau).c_str() : "null");
    if (columns) std::printf(", \"column\": %s", run ? std::to_string(a.column).c_str() : "null");
    std::printf("}}\n");
}

void print_asymmetry_text(bool run, const cls::TimeAsymmetry& a, bool columns) {
    if (!run) return;
    std::printf("asymmetry     Q(%zu) = %.3f of the ranks%s, %.1f standard deviations from the surrogates'%s\n", a.tau, a.q,
                columns ? (" in column " + std::to_string(a.column)).c_str() : "", a.z,
                a.significant ? " (time-irreversible)" : "");
}

/// The exponent's and the model's text lines.
template <class Ev>
void print_exponent_text(const Ev& ev, const std::string& na, const char* divergence_where) {
    if (na.empty()) {
        if (ev.exponent_method == "model")
            std::printf("lyapunov      %.6g +- %.3g per time unit (the model's Jacobians; divergence%s: Rosenstein %.4g, Kantz %.4g)\n",
                        ev.exponent, ev.uncertainty, divergence_where, ev.lyapunov.exponent, ev.lyapunov.kantz_exponent);
        else
            std::printf("lyapunov      %.6g +- %.3g per time unit (Rosenstein%s; Kantz %.6g; %zu coordinates, %.6g with %zu)\n",
                        ev.exponent, ev.uncertainty, divergence_where, ev.lyapunov.kantz_exponent, ev.lyapunov.dimension,
                        ev.lyapunov.check_exponent, ev.lyapunov.check_dimension);
    } else {
        std::printf("lyapunov      n/a (%s)\n", na.c_str());
        std::printf("diagnostic    divergence-curve fit %.4g +- %.3g per time unit", ev.lyapunov.exponent, ev.lyapunov.uncertainty);
        if (ev.lyapunov.ok) std::printf(" (nearest neighbours %.3g times closer than unrelated points)", std::exp(ev.lyapunov.range));
        if (ev.model.accepted) std::printf(", model %.4g +- %.3g", ev.model.exponent, ev.model.uncertainty);
        std::printf(" (no exponent: see above)\n");
    }
    std::printf("model         %s%s\n", ev.model.accepted ? "" : "none: ", ev.model.note.c_str());
}

}  // namespace

int run_series(const SeriesArgs& a) {
    if (!a.curve.empty())  // refused before anything is read or computed
        if (const std::string why = out::output_problem(a.curve, {series_input_file(a.input)}); !why.empty()) {
            std::fprintf(stderr, "snakesweep series: error: --curve: %s\n", why.c_str());
            return kExitBadInput;
        }
    std::vector<double> x, t;
    std::string name;
    double dt = a.dt;
    try {
        if (a.input.find(".h5:") != std::string::npos) read_series_h5(a.input, x, t, name, a.column);
        else read_series_csv(a.input, a.column, x, t, name);
        dt = time_step(t, dt);
        const std::size_t first = first_sample(t, x.size(), dt, a.from);
        x.erase(x.begin(), x.begin() + static_cast<long>(first));
        if (!t.empty()) t.erase(t.begin(), t.begin() + static_cast<long>(first));
    } catch (const std::runtime_error& e) {  // InputError, out::H5Error: the input cannot be read
        std::fprintf(stderr, "snakesweep series: error: %s\n", e.what());
        return kExitBadInput;
    }
    cls::Evidence ev;
    try {
        ev = cls::classify_series(x, dt, a.th);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "snakesweep series: error: %s: %s\n", a.input.c_str(), e.what());
        return kExitBadInput;
    }
    if (!a.curve.empty()) {
        out::OutputFile file(a.curve, {series_input_file(a.input)});
        std::ostream& o = file.stream();
        // the divergence curves, for plotting: mean log distance against time
        o << "# divergence curves of " << name << "; fit region: in_fit = 1; slope / dt = exponent\n"
          << "step,time,rosenstein,in_fit,kantz\n";
        const auto& r = ev.lyapunov.rosenstein;
        const auto& kz = ev.lyapunov.kantz;
        for (std::size_t i = 0; i < r.steps.size(); ++i) {
            o << r.steps[i] << "," << r.steps[i] * ev.dt << "," << r.mean_log[i] << ","
              << (i >= r.fit_first && i <= r.fit_last) << ",";
            if (i < kz.mean_log.size()) o << kz.mean_log[i];
            o << "\n";
        }
        file.commit();  // throws out::IoError: exit 1 (main)
    }
    std::string freqs;
    for (const auto& p : ev.spectrum.peaks) {
        char b[64];
        std::snprintf(b, sizeof b, "%s%.6g%s", freqs.empty() ? "" : ", ", p.freq,
                      p.harmonic_of >= 0 && p.harmonic > 1 ? ("(h" + std::to_string(p.harmonic) + ")").c_str() : "");
        freqs += b;
        if (freqs.size() > 120) break;
    }
    if (a.json) {
        // JSON has no NaN or Inf: a non-finite number is null
        const auto J = [](double v) { return std::isfinite(v) ? exact(v) : std::string("null"); };
        std::printf("{\"series\": %s, \"label\": %s, \"reason\": %s, \"n\": %zu, \"dt\": %s,\n",
                    json_string(name).c_str(), json_string(ev.label).c_str(), json_string(ev.reason).c_str(), ev.n,
                    J(ev.dt).c_str());
        // The exponent only where it means something (chaotic); else null with the reason, and
        // the computed values only under the diagnostic names.
        print_exponent_json(ev, cls::lyapunov_not_applicable(ev));
        std::printf(" \"k01\": %s, \"spectral_entropy\": %s, \"line_share\": %s, \"independent_frequencies\": %d,\n",
                    J(ev.zero_one.K).c_str(), J(ev.spectrum.entropy).c_str(), J(ev.spectrum.line_share).c_str(),
                    ev.spectrum.independent);
        std::printf(" \"frequencies\": [");
        for (std::size_t i = 0; i < ev.spectrum.peaks.size(); ++i)
            std::printf("%s%s", i ? ", " : "", J(ev.spectrum.peaks[i].freq).c_str());
        std::printf("],\n \"embedding\": {\"lag\": %zu, \"dimension\": %zu, \"theiler\": %zu},\n", ev.lag, ev.dimension, ev.theiler);
        std::printf(" \"noise\": {\"estimated\": %s, \"level\": %s, \"relative\": %s, \"difference_order\": %d, "
                    "\"method\": %s},\n",
                    ev.noise.estimated ? "true" : "false", ev.noise.estimated ? J(ev.noise.level).c_str() : "null",
                    ev.noise.estimated ? J(ev.noise.relative).c_str() : "null", ev.noise.order,
                    json_string(ev.noise_method).c_str());
        std::printf(" \"surrogates\": {\"run\": %s, \"data_error\": %s, \"surrogate_min\": %s, \"count\": %d},\n",
                    ev.surrogates_run ? "true" : "false", J(ev.surrogates.data_error).c_str(),
                    J(ev.surrogates.surrogate_min).c_str(), ev.surrogates.surrogates);
        std::printf(" \"weak_determinism\": {\"run\": %s, \"below_all\": %s, \"ratio_min\": %s, \"ratio_max\": %s},\n",
                    ev.weak_run ? "true" : "false", ev.weak.below_all ? "true" : "false",
                    ev.weak_run ? J(ev.weak.ratio_min).c_str() : "null", ev.weak_run ? J(ev.weak.ratio_max).c_str() : "null");
        print_asymmetry_json(ev.asymmetry_run, ev.asymmetry, false);
        return 0;
    }
    std::printf("series        %s (%zu points, dt = %g)\n", terminal_text(name).c_str(), ev.n, ev.dt);
    std::printf("label         %s\n", ev.label.c_str());
    std::printf("because       %s\n", ev.reason.c_str());
    print_exponent_text(ev, cls::lyapunov_not_applicable(ev), "");
    std::printf("0-1 test      K = %.3f (subsampled every %zu)\n", ev.zero_one.K, ev.zero_one.subsample);
    std::printf("spectrum      entropy %.3f, %.1f %% in lines; frequencies %s\n", ev.spectrum.entropy,
                100 * ev.spectrum.line_share, freqs.empty() ? "(none)" : freqs.c_str());
    std::printf("embedding     lag %zu, dimension %zu, Theiler window %zu\n", ev.lag, ev.dimension, ev.theiler);
    if (ev.noise.estimated)
        std::printf("noise         %.3g %% of the standard deviation (differences of order %d)\n", 100 * ev.noise.relative,
                    ev.noise.order);
    else
        std::printf("noise         not estimated (the series is not oversampled)\n");
    if (!ev.noise_method.empty()) std::printf("before fit    %s\n", ev.noise_method.c_str());
    if (ev.surrogates_run)
        std::printf("surrogates    prediction error %.4g vs >= %.4g for %d IAAFT surrogates%s\n", ev.surrogates.data_error,
                    ev.surrogates.surrogate_min, ev.surrogates.surrogates, model_guard_text(ev).c_str());
    if (ev.weak_run)
        std::printf("weak check    short embeddings: error / best surrogate's %.3f to %.3f%s\n", ev.weak.ratio_min,
                    ev.weak.ratio_max, ev.weak.below_all ? " (below every surrogate in all four)" : "");
    print_asymmetry_text(ev.asymmetry_run, ev.asymmetry, false);
    return 0;
}

namespace {

/// Several columns of one file together (--columns): the mixed embedding of multivariate.hpp.
int run_series_columns(const SeriesArgs& a) {
    cls::Columns cols;
    std::vector<std::string> names;
    std::vector<double> t;
    double dt = a.dt;
    try {
        if (!a.column.empty()) throw SeriesInputError("give --column or --columns, not both");
        if (a.columns.size() < 2) throw SeriesInputError("--columns needs at least two columns (one: --column)");
        for (const std::string& c : a.columns) {
            std::vector<double> x, tc;
            std::string name;
            if (a.input.find(".h5:") != std::string::npos) read_series_h5(a.input, x, tc, name, c);
            else read_series_csv(a.input, c, x, tc, name);
            if (std::find(names.begin(), names.end(), name) != names.end())
                throw SeriesInputError("--columns names " + excerpt(name) + " twice");
            cols.push_back(std::move(x));
            names.push_back(name);
            t = tc;
        }
        dt = time_step(t, dt);
        const std::size_t first = first_sample(t, cols[0].size(), dt, a.from);
        for (auto& x : cols) x.erase(x.begin(), x.begin() + static_cast<long>(std::min(first, x.size())));
    } catch (const std::runtime_error& e) {  // InputError, out::H5Error: the input cannot be read
        std::fprintf(stderr, "snakesweep series: error: %s\n", e.what());
        return kExitBadInput;
    }
    cls::MultivariateEvidence ev;
    try {
        ev = cls::classify_multivariate(cols, dt, a.th);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "snakesweep series: error: %s: %s\n", a.input.c_str(), e.what());
        return kExitBadInput;
    }
    auto list = [](const auto& v) {
        std::string s;
        for (const auto& x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
        return s;
    };
    std::string joined;
    for (const auto& n : names) joined += (joined.empty() ? "" : ", ") + n;
    const std::string na = cls::lyapunov_not_applicable(ev);
    if (a.json) {
        const auto J = [](double v) { return std::isfinite(v) ? exact(v) : std::string("null"); };
        std::string jn;
        for (const auto& n : names) jn += (jn.empty() ? "" : ", ") + json_string(n);
        std::printf("{\"columns\": [%s], \"label\": %s, \"reason\": %s, \"n\": %zu, \"dt\": %s,\n", jn.c_str(),
                    json_string(ev.label).c_str(), json_string(ev.reason).c_str(), ev.n, J(ev.dt).c_str());
        print_exponent_json(ev, na);
        std::printf(" \"k01_median\": %s, \"least_line_share\": %s, \"independent_frequencies\": %d,\n", J(ev.k01).c_str(),
                    J(ev.line_share).c_str(), ev.independent);
        std::printf(" \"embedding\": {\"kind\": \"mixed\", \"lags\": [%s], \"delays\": [%s], \"dimension\": %zu, \"theiler\": %zu},\n",
                    list(ev.lags).c_str(), list(ev.delays).c_str(), ev.lyapunov.dimension, ev.theiler);
        std::printf(" \"surrogates\": {\"run\": %s, \"kind\": \"multivariate IAAFT\", \"statistic\": %s, \"data_error\": %s, "
                    "\"surrogate_min\": %s, \"horizon\": %zu, \"count\": %d},\n",
                    ev.surrogates_run ? "true" : "false", !ev.predictor_run ? "\"model error\"" : "\"prediction error\"",
                    J(ev.data_error).c_str(), J(ev.surrogate_min).c_str(), ev.horizon, ev.surrogates);
        print_asymmetry_json(ev.asymmetry_run, ev.asymmetry, true);
        return 0;
    }
    std::printf("series        %s (%zu columns, %zu points, dt = %g)\n", terminal_text(joined).c_str(), names.size(), ev.n, ev.dt);
    std::printf("label         %s\n", ev.label.c_str());
    std::printf("because       %s\n", ev.reason.c_str());
    print_exponent_text(ev, na, " in the mixed embedding");
    std::printf("0-1 test      K = %.3f (median over the columns)\n", ev.k01);
    std::printf("spectrum      least line share %.1f %%; up to %d independent frequencies in a column\n", 100 * ev.line_share,
                ev.independent);
    std::printf("embedding     mixed: lags %s, delays %s (%zu coordinates), Theiler window %zu\n", list(ev.lags).c_str(),
                list(ev.delays).c_str(), ev.lyapunov.dimension, ev.theiler);
    if (ev.surrogates_run && ev.model_guard)
        std::printf("surrogates    model error %.4g vs >= %.4g for %d multivariate IAAFT surrogates\n", ev.model_error,
                    ev.model_surrogate_min, ev.surrogates);
    if (ev.surrogates_run && ev.predictor_run)
        std::printf("surrogates    prediction error %.4g vs >= %.4g for %d multivariate IAAFT surrogates, %zu samples ahead\n",
                    ev.data_error, ev.surrogate_min, ev.surrogates, ev.horizon);
    print_asymmetry_text(ev.asymmetry_run, ev.asymmetry, true);
    return 0;
}

}  // namespace

CommandRunner add_series_command(CLI::App& app) {
    auto args = std::make_shared<SeriesArgs>();
    CLI::App* cmd = app.add_subcommand("series", "classify one time series: fixedpoint, periodic, quasiperiodic, chaotic, noise or undetermined");
    cmd->footer("Example: snakesweep series data.csv --column x --dt 0.01 --json\n"
                "         snakesweep series pd.h5:/runs/000004/joint_yaw --column 3\n"
                "         snakesweep series pd.h5:/runs/000004/omega --columns 0,2,4,6,8   (several at once)");
    cmd->add_option("input", args->input, "CSV file (a header names the columns; a column t or time gives dt), or FILE.h5:/dataset")
        ->required()
        ->type_name("FILE.csv|FILE.h5:/path");
    cmd->add_option("--column", args->column, "column name (CSV) or index (HDF5 2-D dataset); default: the first data column");
    cmd->add_option("--columns", args->columns, "several columns of one system together, comma-separated (a mixed embedding)")
        ->delimiter(',')
        ->type_name("A,B,...");
    cmd->add_option("--dt", args->dt, "sampling interval (default: from the time column, else 1)")->check(CLI::PositiveNumber);
    cmd->add_flag("--json", args->json, "machine-readable output");
    cmd->add_option("--from", args->from, "leave out the samples before this time (a transient)");
    cmd->add_option("--fixedpoint-tail", args->th.fixedpoint_tail, "last quarter's spread / total spread below this: fixedpoint")
        ->capture_default_str();
    cmd->add_option("--line-share", args->th.line_share, "power share in spectral lines above this: (quasi)periodic")
        ->capture_default_str();
    cmd->add_option("--surrogate-margin", args->th.surrogate_margin,
                    "deterministic if the prediction error is below this x the best surrogate's")
        ->capture_default_str();
    cmd->add_option("--curve", args->curve, "write the divergence curves (Rosenstein, Kantz) and the fit region as CSV")
        ->type_name("FILE.csv");
    return [args]() { return args->columns.empty() ? run_series(*args) : run_series_columns(*args); };
}

}  // namespace snake
