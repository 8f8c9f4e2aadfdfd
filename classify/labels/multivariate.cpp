#include "classify/labels/multivariate.hpp"
#include "classify/exponents/global_model.hpp"

#include "classify/signal/fft.hpp"
#include "classify/signal/ranks.hpp"
#include "classify/embedding/knn.hpp"
#include "classify/embedding/noise.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <random>
#include <stdexcept>

namespace snake::cls {

namespace {

constexpr std::size_t kMaxDelaysPerColumn = 3;
constexpr std::size_t kMaxCoordinates = 24;

/// Zero mean, unit standard deviation; throws for a constant or non-finite column.
std::vector<double> scaled(const std::vector<double>& x, std::size_t c) {
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]))
            throw std::invalid_argument("column " + std::to_string(c) + ": value " + std::to_string(i) + " is not finite");
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    double var = 0;
    for (double v : x) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / static_cast<double>(x.size()));
    if (!(sd > 0)) throw std::invalid_argument("column " + std::to_string(c) + " is constant");
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = (x[i] - mean) / sd;
    return y;
}

std::size_t total(const std::vector<std::size_t>& delays) { return std::accumulate(delays.begin(), delays.end(), std::size_t{0}); }

}  // namespace

MixedEmbedding mixed_embedding(const Columns& columns, const std::vector<std::size_t>& lags,
                               const std::vector<std::size_t>& delays) {
    MixedEmbedding m;
    m.lags = lags;
    m.delays = delays;
    const std::size_t n = columns.empty() ? 0 : columns[0].size();
    for (std::size_t c = 0; c < columns.size(); ++c) m.span = std::max(m.span, (delays[c] - 1) * lags[c]);
    m.e.m = total(delays);
    if (n <= m.span) return m;
    m.e.n = n - m.span;
    m.e.points.resize(m.e.n * m.e.m);
    for (std::size_t i = 0; i < m.e.n; ++i) {
        std::size_t k = 0;
        for (std::size_t c = 0; c < columns.size(); ++c)
            for (std::size_t d = 0; d < delays[c]; ++d) m.e.points[i * m.e.m + k++] = columns[c][i + m.span - d * lags[c]];
    }
    return m;
}

double mixed_false_neighbours(const Columns& columns, const std::vector<std::size_t>& lags,
                              const std::vector<std::size_t>& delays, std::size_t c, std::size_t theiler) {
    // The rows that exist with the extra delay; the tree over the old coordinates of those rows.
    std::vector<std::size_t> more = delays;
    ++more[c];
    const MixedEmbedding old = mixed_embedding(columns, lags, delays), now = mixed_embedding(columns, lags, more);
    if (now.e.n < 10) return 1.0;
    const std::size_t shift = now.span - old.span;  // row i of `now` ends where row i + shift of `old` does
    const std::size_t m = old.e.m;
    const double* base = old.e.points.data() + shift * m;
    Cloud cloud{base, now.e.n, m};
    KdTree tree(static_cast<int>(m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    const std::vector<double>& x = columns[c];
    const std::size_t extra_back = delays[c] * lags[c];  // the new coordinate: x_c(t - delays x lag)
    std::size_t falses = 0, counted = 0;
    const std::size_t step = std::max<std::size_t>(1, now.e.n / 4000);
    for (std::size_t i = 0; i < now.e.n; i += step) {
        TheilerNearest nn(i, theiler);
        tree.findNeighbors(nn, base + i * m, nanoflann::SearchParams());
        if (!nn.size()) continue;
        const std::size_t j = nn.index();
        const double d = std::sqrt(nn.dist2());
        const double extra = std::fabs(x[i + now.span - extra_back] - x[j + now.span - extra_back]);
        ++counted;
        // Kennel's two criteria; the columns have unit standard deviation
        if ((d > 0 && extra / d > 10.0) || std::sqrt(d * d + extra * extra) > 2.0 * std::sqrt(static_cast<double>(m + 1))) ++falses;
    }
    return counted ? static_cast<double>(falses) / static_cast<double>(counted) : 1.0;
}

std::vector<std::size_t> choose_mixed_delays(const Columns& columns, const std::vector<std::size_t>& lags,
                                             std::size_t theiler) {
    std::vector<std::size_t> delays(columns.size(), 1);
    double prev = 1.0;
    while (total(delays) < kMaxCoordinates) {
        double best = 2.0;
        std::size_t pick = columns.size();
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (delays[c] >= kMaxDelaysPerColumn) continue;
            const double f = mixed_false_neighbours(columns, lags, delays, c, theiler);
            if (f < best) {
                best = f;
                pick = c;
            }
        }
        if (pick == columns.size()) break;
        if (prev < 1.0 && (best > 0.8 * prev || (best < 0.1 && best > 0.5 * prev))) break;  // levelled off
        ++delays[pick];
        if (best < 0.01) break;
        prev = best;
    }
    return delays;
}

namespace {
/// z / |z|, and 1 for z = 0 (the direction std::arg gives it: angle 0).
std::complex<double> unit(std::complex<double> z) {
    const double a = std::abs(z);
    return a > 0 ? z / a : std::complex<double>(1, 0);
}
}  // namespace

Columns multivariate_iaaft(const Columns& columns, std::uint64_t seed, int iterations) {
    const std::size_t nc = columns.size(), n = columns.empty() ? 0 : columns[0].size();
    // each column's sorted values, spectrum's amplitudes and conjugate phase factors e^(-i phase)
    std::vector<std::vector<double>> sorted(nc), amp(nc);
    std::vector<std::vector<std::complex<double>>> back(nc);
    for (std::size_t c = 0; c < nc; ++c) {
        sorted[c] = columns[c];
        std::sort(sorted[c].begin(), sorted[c].end());
        const auto X = rfft(columns[c]);
        amp[c].resize(X.size());
        back[c].resize(X.size());
        for (std::size_t k = 0; k < X.size(); ++k) {
            amp[c][k] = std::abs(X[k]);
            back[c][k] = std::conj(unit(X[k]));
        }
    }
    Columns s = columns;
    std::mt19937_64 rng(seed);
    for (auto& col : s) std::shuffle(col.begin(), col.end(), rng);
    std::vector<std::size_t> order(n);
    std::vector<std::vector<std::complex<double>>> S(nc);
    RankBuffers work;
    std::vector<double> before;
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t c = 0; c < nc; ++c) S[c] = rfft(s[c]);
        const std::size_t bins = S[0].size();
        for (std::size_t k = 0; k < bins; ++k) {
            // The common rotation alpha that brings the surrogate's phases closest to the data's:
            // alpha = atan2(sum sin dpsi, sum cos dpsi) with dpsi = arg S - phase, the angle of
            // sum e^(i dpsi); each column then takes amp e^(i (phase + alpha)). No angle is
            // computed: e^(i dpsi) = unit(S) e^(-i phase), e^(i (phase + alpha)) = unit(X) rot.
            std::complex<double> sum(0, 0);
            for (std::size_t c = 0; c < nc; ++c) sum += unit(S[c][k]) * back[c][k];
            const std::complex<double> rot = unit(sum);
            for (std::size_t c = 0; c < nc; ++c) S[c][k] = amp[c][k] * (std::conj(back[c][k]) * rot);
        }
        bool changed = false;  // converged once no column's rank order changes any more
        for (std::size_t c = 0; c < nc; ++c) {
            before = s[c];
            s[c] = irfft(S[c], n);
            rank_order(s[c], work, order);  // ties by index: the same order on every machine
            for (std::size_t r = 0; r < n; ++r) s[c][order[r]] = sorted[c][r];
            changed = changed || s[c] != before;
        }
        if (!changed) break;
    }
    return s;
}

double mixed_prediction_error(const Columns& columns, const MixedEmbedding& m, std::size_t horizon, std::size_t theiler,
                              std::size_t k) {
    if (m.e.n <= horizon + 2 * theiler + k + 10) return 1.0;
    const std::size_t usable = m.e.n - horizon;
    Cloud cloud{m.e.points.data(), usable, m.e.m};
    KdTree tree(static_cast<int>(m.e.m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    std::vector<double> var(columns.size(), 0.0);
    for (std::size_t c = 0; c < columns.size(); ++c) {
        const double mean = std::accumulate(columns[c].begin(), columns[c].end(), 0.0) / static_cast<double>(columns[c].size());
        for (double v : columns[c]) var[c] += (v - mean) * (v - mean);
        var[c] /= static_cast<double>(columns[c].size());
    }
    const std::size_t stride = std::max<std::size_t>(1, usable / 2000);
    double err = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < usable; i += stride) {
        TheilerKNearest nn(i, theiler, k);
        tree.findNeighbors(nn, &m.e.points[i * m.e.m], nanoflann::SearchParams());
        if (nn.indices().empty()) continue;
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (!(var[c] > 0)) continue;
            double pred = 0;
            for (std::size_t j : nn.indices()) pred += columns[c][j + m.span + horizon];
            pred /= static_cast<double>(nn.indices().size());
            const double d = pred - columns[c][i + m.span + horizon];
            err += d * d / var[c];
        }
        ++count;
    }
    return count ? err / static_cast<double>(count * columns.size()) : 1.0;
}

ExponentStatus exponent_status(const MultivariateEvidence& e) {
    return exponent_status(e.rule, e.independent, exponent_choice(e), e.lyapunov);
}

std::string lyapunov_not_applicable(const MultivariateEvidence& e) { return exponent_status(e).why; }

namespace {

// The stages of classify_multivariate, in its order; each fills its part of the evidence.

/// The columns checked (as classify_multivariate's contract says) and scaled.
Columns checked_columns(const Columns& raw, double dt) {
    if (raw.empty()) throw std::invalid_argument("no columns");
    const std::size_t n = raw[0].size();
    if (n < 200) throw std::invalid_argument("too few points: " + std::to_string(n) + " (need at least 200)");
    for (std::size_t c = 0; c < raw.size(); ++c)
        if (raw[c].size() != n) throw std::invalid_argument("column " + std::to_string(c) + " has another length");
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("the time step must be > 0");
    Columns x(raw.size());
    for (std::size_t c = 0; c < raw.size(); ++c) x[c] = scaled(raw[c], c);
    return x;
}

/// What the columns show one by one: whether every one settles, the longest mean period (at
/// most n / 20), the median length in mean periods; the lags, the median 0-1 K, the smallest
/// line share and the most independent lines into `ev`.
struct ColumnSummary {
    bool settled = true;
    std::size_t period = 0;
    double mean_periods = 0;
};
ColumnSummary summarize_columns(const Columns& x, double dt, const Thresholds& th, MultivariateEvidence& ev) {
    const std::size_t n = ev.n;
    ColumnSummary sum;
    for (const auto& col : x) sum.settled = sum.settled && value_range(col, 3 * n / 4, n) / value_range(col, 0, n) < th.fixedpoint_tail;
    std::vector<double> ks;
    std::vector<double> periods;  // each column's length in mean periods
    ev.line_share = 1;
    for (const auto& col : x) {
        const std::size_t lag = choose_lag(col);
        ev.lags.push_back(lag);
        ks.push_back(zero_one_test(col, lag).K);
        const SpectralSummary sp = line_spectrum(col, dt);
        ev.line_share = std::min(ev.line_share, sp.sharp_share);
        ev.independent = std::max(ev.independent, sp.independent);
        const std::size_t p = mean_period(col);
        sum.period = std::max(sum.period, std::min<std::size_t>(p, n / 20));
        periods.push_back(static_cast<double>(n) / static_cast<double>(p));
    }
    std::sort(periods.begin(), periods.end());
    sum.mean_periods = periods[periods.size() / 2];
    std::sort(ks.begin(), ks.end());
    ev.k01 = ks[ks.size() / 2];
    return sum;
}

/// The states the global model is fitted to: the columns themselves for a flow, the mixed delay
/// vectors (the evidence's lags and delays) for a map.
StateSeries model_states(const Columns& cols, bool flow, const MultivariateEvidence& ev) {
    return flow ? states_of_columns(cols) : states_of_embedding(mixed_embedding(cols, ev.lags, ev.delays).e);
}

/// The embedding and the exponent: the delays (from at most 8192 samples, `head`), the Theiler
/// window, the global model (of the columns' derivative for a flow, every lag > 1; of the next
/// mixed delay vector for a map, every lag 1), the divergence of neighbours.
struct Exponents {
    bool flow = true;             ///< every lag > 1
    std::size_t steps = 0;        ///< the divergence curve's length
    ExponentChoice exponent;
};
Exponents estimate_exponents(const Columns& x, const Columns& head, double dt, const ColumnSummary& sum,
                             MultivariateEvidence& ev) {
    std::size_t max_lag = 0;
    for (std::size_t lag : ev.lags) max_lag = std::max(max_lag, lag);
    const std::size_t fnn_theiler = std::max<std::size_t>(max_lag, 1);
    ev.delays = choose_mixed_delays(head, ev.lags, fnn_theiler);
    std::size_t reach = 0;
    for (std::size_t c = 0; c < x.size(); ++c) reach = std::max(reach, ev.delays[c] * ev.lags[c]);
    ev.theiler = std::max(reach, sum.period);
    const MixedEmbedding me = mixed_embedding(x, ev.lags, ev.delays);
    Exponents out;
    bool map = true;
    for (std::size_t l : ev.lags) {
        map = map && l == 1;
        out.flow = out.flow && l > 1;
    }
    if (map || out.flow) ev.model = model_exponent(model_states(x, out.flow, ev), dt, out.flow);
    else ev.model.note = "not tried: some columns are sampled as a map (lag 1), others as a flow";
    // The divergence of neighbours: the exponent where no model is accepted; beside an accepted
    // model only a second estimate, over the first curve length (not lengthened until it
    // saturates: in a high-dimensional embedding it never comes close, and each doubling costs
    // a full pass).
    out.steps = std::max<std::size_t>(3 * sum.period, 10 * max_lag);
    ev.lyapunov = ev.model.accepted ? divergence_exponent(me.e, dt, ev.theiler, std::min<std::size_t>(out.steps, 400))
                                    : saturated_divergence_exponent(me.e, dt, ev.theiler, out.steps);
    ev.lyapunov.lag = max_lag;  // (its dimension is the embedding's, me.e.m)
    if (ev.lyapunov.status == LyapunovResult::Status::too_few_points)
        throw std::invalid_argument("too few points for the chosen embedding: " + ev.lyapunov.note);
    ev.local_maps.note = "not tried: several columns (the model above stands for them)";
    out.exponent = choose_exponent(ev.model, ev.local_maps, ev.lyapunov, sum.mean_periods);
    return out;
}

/// The column whose statistics change most along the record.
void pick_stationarity(const Columns& x, double dt, MultivariateEvidence& ev) {
    for (std::size_t c = 0; c < x.size(); ++c) {
        const Stationarity st = stationarity_test(x[c], mean_period(x[c]), dt);
        const auto weight = [](const Stationarity& s) { return s.tested ? s.f / s.threshold : -1.0; };
        if (c == 0 || weight(st) > weight(ev.stationarity)) {
            ev.stationarity = st;
            ev.stationarity_column = c;
        }
    }
}

constexpr int kSurrogates = 19;

/// Each column's time-reversal asymmetry, of the data and of the guard's surrogates (judged
/// only if the label is still noise).
struct AsymmetryData {
    std::vector<std::vector<std::size_t>> taus;
    std::vector<std::vector<double>> data;
    std::vector<std::vector<std::vector<double>>> surrogates;
};

/// The noise guard: with an accepted model, its out-of-sample error against multivariate
/// surrogates' (a global predictor needs no close neighbours, which a high-dimensional
/// embedding lacks); where no model is accepted or it does not beat them, the locally
/// constant predictor in the chosen embedding and in a short one (a quarter of each lag, 3
/// delays per column), each at three horizons: the combination where the data do best decides.
/// The smoothness the broadband stage weighs against "noise" is judged as for one column: the
/// data's error in the chosen embedding a lag ahead, and the roughest column's noise level.
Determinism noise_guard(const Columns& head, double dt, const Thresholds& th, bool flow, MultivariateEvidence& ev,
                        AsymmetryData& q) {
    const std::size_t n_columns = head.size();
    ev.surrogates_run = true;
    ev.surrogates = kSurrogates;
    bool deterministic = false;
    std::string errors;
    ev.model_guard = ev.model.accepted;
    if (ev.model_guard) {
        ev.model_error = fit_model(model_states(head, flow, ev), dt, flow, ev.model.fit.degree).error;
        ev.model_surrogate_min = 1e300;
        for (int s = 0; s < kSurrogates; ++s)
            ev.model_surrogate_min =
                std::min(ev.model_surrogate_min,
                         fit_model(model_states(multivariate_iaaft(head, 7 + static_cast<std::uint64_t>(s)), flow, ev), dt, flow,
                                   ev.model.fit.degree)
                             .error);
        deterministic = ev.model_error < th.surrogate_margin * ev.model_surrogate_min;
        errors = "model error " + std::to_string(ev.model_error) + " vs >= " + std::to_string(ev.model_surrogate_min) +
                 " for multivariate surrogates";
    }
    // The locally constant predictor (the same surrogates: the same seeds).
    ev.predictor_run = !deterministic;
    ev.data_error = ev.surrogate_min = std::nan("");
    // what the broadband stage weighs against "noise", as for one column: the error a lag
    // ahead in the chosen embedding and the roughest column's measurement noise
    double smooth_error = std::nan(""), noise_level = std::nan("");
    q.taus.assign(n_columns, {});
    q.data.assign(n_columns, {});
    q.surrogates.assign(n_columns, {});
    if (ev.predictor_run) {
        std::vector<std::size_t> lags_sorted = ev.lags;
        std::sort(lags_sorted.begin(), lags_sorted.end());
        const std::size_t lag = lags_sorted[lags_sorted.size() / 2];
        struct Guard {
            std::vector<std::size_t> lags, delays;
            std::size_t horizon;
            double data = 0, best = 1e300;
        };
        std::vector<Guard> guards;
        std::vector<std::size_t> short_lags(n_columns),
            short_delays(n_columns, std::clamp<std::size_t>(kMaxCoordinates / n_columns, 1, 3));
        for (std::size_t c = 0; c < n_columns; ++c) short_lags[c] = std::max<std::size_t>(1, ev.lags[c] / 4);
        for (std::size_t h : {std::size_t{1}, std::max<std::size_t>(1, lag / 4), lag}) {
            guards.push_back({ev.lags, ev.delays, h});
            guards.push_back({short_lags, short_delays, h});
        }
        for (Guard& g : guards) g.data = mixed_prediction_error(head, mixed_embedding(head, g.lags, g.delays), g.horizon, ev.theiler);
        for (std::size_t c = 0; c < n_columns; ++c) {
            q.taus[c] = asymmetry_delays(ev.lags[c]);
            q.data[c] = rank_asymmetry(head[c], q.taus[c]);
        }
        for (int s = 0; s < kSurrogates; ++s) {
            const Columns sur = multivariate_iaaft(head, 7 + static_cast<std::uint64_t>(s));
            for (Guard& g : guards)
                g.best = std::min(g.best, mixed_prediction_error(sur, mixed_embedding(sur, g.lags, g.delays), g.horizon, ev.theiler));
            for (std::size_t c = 0; c < n_columns; ++c) q.surrogates[c].push_back(rank_asymmetry(sur[c], q.taus[c]));
        }
        const Guard& a_lag_ahead = guards[guards.size() - 2];  // {chosen, short} x {1, lag / 4, lag}
        smooth_error = a_lag_ahead.data;
        noise_level = 0;
        for (std::size_t c = 0; c < n_columns && std::isfinite(noise_level); ++c) {
            const NoiseEstimate e = estimate_noise(head[c], ev.lags[c]);
            noise_level = e.estimated ? std::max(noise_level, e.relative) : std::nan("");
        }
        std::size_t pick = 0;
        for (std::size_t i = 0; i < guards.size(); ++i)
            if (guards[i].data / guards[i].best < guards[pick].data / guards[pick].best) pick = i;
        ev.horizon = guards[pick].horizon;
        ev.data_error = guards[pick].data;
        ev.surrogate_min = guards[pick].best;
        ev.guard_short = pick % 2 == 1;
        deterministic = ev.data_error < th.surrogate_margin * ev.surrogate_min;
        errors += (errors.empty() ? "" : "; ") + std::string("prediction error ") + std::to_string(ev.data_error) + " vs >= " +
                  std::to_string(ev.surrogate_min) + " for multivariate surrogates, " + std::to_string(ev.horizon) +
                  " samples ahead" + (ev.guard_short ? " in the short embedding" : "");
        if (pick != guards.size() - 2)  // the error the smoothness is judged by (broadband_stage), where it is another
            errors += "; a lag ahead in the chosen embedding " + std::to_string(a_lag_ahead.data) + " vs >= " +
                      std::to_string(a_lag_ahead.best);
    }
    return Determinism{deterministic, errors, smooth_error, noise_level};
}

/// A chaotic label's exponent from the divergence: the same slope with one delay more per
/// column? (The check may unresolve it.)
void check_dimension(const Columns& x, double dt, std::size_t steps, MultivariateEvidence& ev) {
    std::vector<std::size_t> more = ev.delays;
    for (std::size_t& d : more) ++d;
    const MixedEmbedding wider = mixed_embedding(x, ev.lags, more);
    const LyapunovResult r = saturated_divergence_exponent(wider.e, dt, ev.theiler, steps, kCheckReferences, false);
    ev.lyapunov.check_dimension = wider.e.m;
    ev.lyapunov.check_exponent = r.ok ? r.exponent : std::nan("");
}

/// Not predictable, but a column that is not time-reversible is not the noise the surrogates
/// stand for (classify.hpp, surrogates.hpp).
Verdict revisit_noise_by_asymmetry(const Verdict& v, const AsymmetryData& q, const Thresholds& th, const std::string& errors,
                                   MultivariateEvidence& ev) {
    ev.asymmetry_run = true;
    for (std::size_t c = 0; c < q.taus.size(); ++c) {
        TimeAsymmetry a = judge_asymmetry(q.data[c], q.surrogates[c], q.taus[c]);
        a.column = c;
        if (c == 0 || more_telling(a, ev.asymmetry)) ev.asymmetry = a;
    }
    NoiseRevisit checks;
    checks.asymmetry = &ev.asymmetry;
    checks.surrogates = kSurrogates;
    checks.margin = th.surrogate_margin;
    checks.errors = errors;
    checks.whose = "column " + std::to_string(ev.asymmetry.column) + " has ";
    return revisit_noise(v, checks);
}

}  // namespace

MultivariateEvidence classify_multivariate(const Columns& raw, double dt, const Thresholds& th) {
    const Columns x = checked_columns(raw, dt);
    MultivariateEvidence ev;
    ev.n = x[0].size();
    ev.dt = dt;
    const ColumnSummary sum = summarize_columns(x, dt, th, ev);
    if (auto v = settled_stage(sum.settled, "every column's last quarter varies by less than " + std::to_string(th.fixedpoint_tail) +
                                                " of its spread"))
        return record(ev, *v);
    Columns head(x.size());  // the delays and the noise guard from at most 8192 samples
    for (std::size_t c = 0; c < x.size(); ++c)
        head[c].assign(x[c].begin(), x[c].begin() + static_cast<long>(std::min<std::size_t>(ev.n, 8192)));
    const Exponents ex = estimate_exponents(x, head, dt, sum, ev);
    record(ev, ex.exponent);
    // (as for one series, classify.cpp: a resolved positive exponent overrules sharp lines)
    const std::optional<Verdict> lines = line_stage(ev.line_share, ev.independent, th, true);
    ev.lines_overruled =
        lines && lines_overruled(ex.exponent, ev.lyapunov, static_cast<double>(ev.n) / sum.mean_periods * dt);
    if (lines && !ev.lines_overruled) return record(ev, *lines);
    pick_stationarity(x, dt, ev);
    AsymmetryData q;
    const Determinism d = noise_guard(head, dt, th, ex.flow, ev, q);
    Verdict v = broadband_stage(d, ev.line_share, ex.exponent, ev.lyapunov);
    if (v.label == Label::chaotic && ex.exponent.method == ExponentMethod::divergence && ev.lyapunov.resolved()) {
        check_dimension(x, dt, ex.steps, ev);
        v = broadband_stage(d, ev.line_share, ex.exponent, ev.lyapunov);
    }
    v = stationarity_stage(v, ev.stationarity, "column " + std::to_string(ev.stationarity_column) + ": ");
    if (ev.lines_overruled) v.reason += lines_overruled_reason(ev.line_share, ex.exponent.method, true);
    if (v.label == Label::noise && ev.predictor_run) v = revisit_noise_by_asymmetry(v, q, th, d.errors, ev);
    record(ev, v);
    return ev;
}

}  // namespace snake::cls
