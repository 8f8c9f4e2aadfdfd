#include "classify/embedding/surrogates.hpp"

#include "classify/signal/fft.hpp"
#include "classify/signal/ranks.hpp"
#include "classify/embedding/knn.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace snake::cls {

std::vector<double> iaaft(const std::vector<double>& x, std::uint64_t seed, int iterations) {
    const std::size_t n = x.size();
    std::vector<double> sorted(x);
    std::sort(sorted.begin(), sorted.end());
    const auto X = rfft(x);
    std::vector<double> amp(X.size());
    for (std::size_t k = 0; k < X.size(); ++k) amp[k] = std::abs(X[k]);
    std::vector<double> s(x);
    std::mt19937_64 rng(seed);
    std::shuffle(s.begin(), s.end(), rng);
    // Up to `iterations` rounds, and fewer once the rank order no longer changes (the fixed
    // point of Schreiber and Schmitz's iteration: a further round returns the same series).
    std::vector<std::size_t> order(n, n), ranked;
    RankBuffers work;
    for (int it = 0; it < iterations; ++it) {
        auto S = rfft(s);
        for (std::size_t k = 0; k < S.size(); ++k) {
            const double a = std::abs(S[k]);
            S[k] = a > 0 ? S[k] * (amp[k] / a) : std::complex<double>(amp[k], 0);
        }
        s = irfft(S, n);
        rank_order(s, work, ranked);  // ties by index: the same order on every machine
        bool changed = false;
        for (std::size_t r = 0; r < n; ++r) {
            const std::size_t i = ranked[r];
            changed = changed || order[r] != i;
            order[r] = i;
            s[i] = sorted[r];
        }
        if (!changed) break;
    }
    return s;
}

double prediction_error(const std::vector<double>& x, std::size_t m, std::size_t lag, std::size_t horizon,
                        std::size_t theiler, std::size_t k) {
    const Embedding e = embed(x, m, lag);
    if (e.n <= horizon + 2 * theiler + k + 10) return 1.0;
    const std::size_t usable = e.n - horizon;
    Cloud cloud{e.points.data(), usable, m};
    KdTree tree(static_cast<int>(m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    double var = 0;
    for (double v : x) var += (v - mean) * (v - mean);
    var /= x.size();
    const std::size_t stride = std::max<std::size_t>(1, usable / 2000);
    double err = 0;
    std::size_t count = 0;
    const std::size_t last = (m - 1) * lag;  // the newest coordinate of a delay vector
    for (std::size_t i = 0; i < usable; i += stride) {
        TheilerKNearest nn(i, theiler, k);
        tree.findNeighbors(nn, &e.points[i * m], nanoflann::SearchParams());
        if (nn.indices().empty()) continue;
        double pred = 0;
        for (std::size_t j : nn.indices()) pred += x[j + last + horizon];
        pred /= static_cast<double>(nn.indices().size());
        const double d = pred - x[i + last + horizon];
        err += d * d;
        ++count;
    }
    return count && var > 0 ? err / count / var : 1.0;
}

SurrogateSet surrogate_set(const std::vector<double>& x, int count, std::uint64_t seed) {
    SurrogateSet set;
    set.head.assign(x.begin(), x.begin() + static_cast<long>(std::min<std::size_t>(x.size(), 8192)));
    for (int i = 0; i < count; ++i) set.series.push_back(iaaft(set.head, seed + static_cast<std::uint64_t>(i)));
    return set;
}

SurrogateTest surrogate_test(const SurrogateSet& set, std::size_t m, std::size_t lag, std::size_t horizon, std::size_t theiler) {
    SurrogateTest t;
    t.data_error = prediction_error(set.head, m, lag, horizon, theiler);
    t.surrogate_min = 1e300;
    const int n = static_cast<int>(set.series.size());
    for (const std::vector<double>& s : set.series) {
        const double e = prediction_error(s, m, lag, horizon, theiler);
        t.surrogate_min = std::min(t.surrogate_min, e);
        t.surrogate_mean += e / n;
    }
    t.surrogates = n;
    t.deterministic = t.data_error < 0.8 * t.surrogate_min;
    return t;
}

WeakDeterminism weak_determinism(const SurrogateSet& set, std::size_t lag) {
    const std::vector<double>& x = set.head;
    const std::size_t delay = std::max<std::size_t>(1, lag / 4);
    struct Probe {
        std::size_t m, horizon, theiler;
        double data = 0, best = 1e300;
    };
    std::vector<Probe> probes;
    for (std::size_t m : {std::size_t{4}, std::size_t{8}})
        for (std::size_t h : {std::size_t{1}, delay}) probes.push_back({m, h, std::max(lag, m * delay)});
    for (Probe& p : probes) p.data = prediction_error(x, p.m, delay, p.horizon, p.theiler);
    for (const std::vector<double>& s : set.series)
        for (Probe& p : probes) p.best = std::min(p.best, prediction_error(s, p.m, delay, p.horizon, p.theiler));
    WeakDeterminism w;
    w.below_all = true;
    w.ratio_min = 1e300;
    w.ratio_max = 0;
    for (const Probe& p : probes) {
        const double r = p.data / p.best;
        w.below_all = w.below_all && p.data < p.best;
        w.ratio_min = std::min(w.ratio_min, r);
        w.ratio_max = std::max(w.ratio_max, r);
    }
    return w;
}

std::vector<double> rank_asymmetry(const std::vector<double>& x, const std::vector<std::size_t>& taus) {
    const std::size_t n = x.size();
    const std::vector<std::size_t> order = rank_order(x);
    std::vector<double> r(n);
    for (std::size_t k = 0; k < n; ++k) r[order[k]] = static_cast<double>(k) / static_cast<double>(n);
    std::vector<double> q;
    for (std::size_t tau : taus) {
        double s2 = 0, s3 = 0;
        for (std::size_t i = 0; i + tau < n; ++i) {
            const double d = r[i + tau] - r[i];
            s2 += d * d;
            s3 += d * d * d;
        }
        const double m = static_cast<double>(n > tau ? n - tau : 1);
        q.push_back(s2 > 0 ? (s3 / m) / std::pow(s2 / m, 1.5) : 0.0);
    }
    return q;
}

std::vector<std::size_t> asymmetry_delays(std::size_t lag) {
    std::vector<std::size_t> taus;
    for (std::size_t t : {std::size_t{1}, lag / 4, lag / 2, lag})
        if (t >= 1 && std::find(taus.begin(), taus.end(), t) == taus.end()) taus.push_back(t);
    return taus;
}

TimeAsymmetry judge_asymmetry(const std::vector<double>& data_q, const std::vector<std::vector<double>>& surrogate_q,
                              const std::vector<std::size_t>& taus) {
    TimeAsymmetry a;
    if (surrogate_q.size() < 2) return a;
    const double count = static_cast<double>(surrogate_q.size());
    for (std::size_t j = 0; j < taus.size(); ++j) {
        double mean = 0, lo = 1e300, hi = -1e300;
        for (const auto& sq : surrogate_q) {
            mean += sq[j] / count;
            lo = std::min(lo, sq[j]);
            hi = std::max(hi, sq[j]);
        }
        double var = 0;
        for (const auto& sq : surrogate_q) var += (sq[j] - mean) * (sq[j] - mean) / (count - 1);
        const double sd = std::sqrt(var);
        TimeAsymmetry here;
        here.z = sd > 0 ? (data_q[j] - mean) / sd : 0.0;
        here.q = data_q[j];
        here.tau = taus[j];
        here.significant = (here.q < lo || here.q > hi) && std::fabs(here.z) > kAsymmetryZ;
        if (j == 0 || more_telling(here, a)) a = here;  // the largest |z|, among the significant delays if any
    }
    return a;
}

bool more_telling(const TimeAsymmetry& a, const TimeAsymmetry& b) {
    if (a.significant != b.significant) return a.significant;
    return std::fabs(a.z) > std::fabs(b.z);
}

TimeAsymmetry time_asymmetry(const SurrogateSet& set, std::size_t lag) {
    const std::vector<std::size_t> taus = asymmetry_delays(lag);
    std::vector<std::vector<double>> sq;
    for (const auto& s : set.series) sq.push_back(rank_asymmetry(s, taus));
    return judge_asymmetry(rank_asymmetry(set.head, taus), sq, taus);
}

}  // namespace snake::cls
