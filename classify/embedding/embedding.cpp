#include "classify/embedding/embedding.hpp"

#include "classify/embedding/knn.hpp"
#include "classify/signal/ranks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace snake::cls {

Embedding embed(const std::vector<double>& x, std::size_t m, std::size_t lag) {
    Embedding e;
    e.m = m;
    e.lag = lag;
    if (x.size() <= (m - 1) * lag) return e;
    e.n = x.size() - (m - 1) * lag;
    e.points.resize(e.n * m);
    for (std::size_t i = 0; i < e.n; ++i)
        for (std::size_t d = 0; d < m; ++d) e.points[i * m + d] = x[i + d * lag];
    return e;
}

namespace {

/// The equal-probability bin (0 .. bins-1) of every sample, from its rank (ties by index).
std::vector<std::size_t> rank_bins(const std::vector<double>& x, std::size_t bins) {
    const std::vector<std::size_t> order = rank_order(x);
    std::vector<std::size_t> bin(x.size());
    for (std::size_t r = 0; r < order.size(); ++r) bin[order[r]] = r * bins / order.size();
    return bin;
}

double binned_mutual_information(const std::vector<std::size_t>& bin, std::size_t lag, std::size_t bins) {
    const std::size_t n = bin.size() - lag;
    std::vector<double> joint(bins * bins, 0), pa(bins, 0), pb(bins, 0);
    for (std::size_t i = 0; i < n; ++i) {
        joint[bin[i] * bins + bin[i + lag]] += 1;
        pa[bin[i]] += 1;
        pb[bin[i + lag]] += 1;
    }
    double mi = 0;
    for (std::size_t a = 0; a < bins; ++a)
        for (std::size_t b = 0; b < bins; ++b) {
            const double p = joint[a * bins + b] / n;
            if (p > 0) mi += p * std::log(p / (pa[a] / n * pb[b] / n));
        }
    return mi;
}

}  // namespace

double mutual_information(const std::vector<double>& x, std::size_t lag, std::size_t bins) {
    return binned_mutual_information(rank_bins(x, bins), lag, bins);
}

std::size_t choose_lag(const std::vector<double>& x, std::size_t max_lag) {
    if (max_lag == 0) max_lag = std::min<std::size_t>(x.size() / 10, 500);
    max_lag = std::max<std::size_t>(max_lag, 1);
    // Not oversampled (a map, or noise): successive samples are not strongly alike (lag-1
    // autocorrelation below 0.5; a map that alternates, as coupled logistic maps do, has a
    // strongly negative one), and the lag is 1.
    {
        const double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
        double c0 = 0, c1 = 0;
        for (std::size_t i = 0; i < x.size(); ++i) c0 += (x[i] - mean) * (x[i] - mean);
        for (std::size_t i = 0; i + 1 < x.size(); ++i) c1 += (x[i] - mean) * (x[i + 1] - mean);
        if (c0 > 0 && c1 / c0 < 0.5) return 1;
    }
    constexpr std::size_t kBins = kMutualInformationBins;
    const std::vector<std::size_t> bin = rank_bins(x, kBins);  // the ranks do not depend on the lag
    double prev = binned_mutual_information(bin, 1, kBins);
    for (std::size_t lag = 2; lag <= max_lag; ++lag) {
        const double mi = binned_mutual_information(bin, lag, kBins);
        if (mi > prev) return lag - 1;  // first minimum
        prev = mi;
    }
    // no minimum: first drop of the autocorrelation below 1/e
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    double c0 = 0;
    for (double v : x) c0 += (v - mean) * (v - mean);
    for (std::size_t lag = 1; lag <= max_lag; ++lag) {
        double c = 0;
        for (std::size_t i = 0; i + lag < x.size(); ++i) c += (x[i] - mean) * (x[i + lag] - mean);
        if (c / c0 < std::exp(-1.0)) return lag;
    }
    return 1;
}

double false_neighbours(const std::vector<double>& x, std::size_t m, std::size_t lag, std::size_t theiler) {
    const Embedding e = embed(x, m, lag), e1 = embed(x, m + 1, lag);
    if (e1.n < 10) return 1.0;
    Cloud cloud{e.points.data(), e1.n, m};  // only points that exist in m + 1 dimensions
    KdTree tree(static_cast<int>(m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    double sd = 0, mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    for (double v : x) sd += (v - mean) * (v - mean);
    sd = std::sqrt(sd / x.size());
    std::size_t falses = 0, counted = 0;
    const std::size_t step = std::max<std::size_t>(1, e1.n / 5000);  // at most ~5000 queries
    for (std::size_t i = 0; i < e1.n; i += step) {
        TheilerNearest nn(i, theiler);
        tree.findNeighbors(nn, &e.points[i * m], nanoflann::SearchParams());
        if (!nn.size()) continue;
        const double d = std::sqrt(nn.dist2());
        const double extra = std::fabs(x[i + m * lag] - x[nn.index() + m * lag]);
        ++counted;
        if ((d > 0 && extra / d > 10.0) || std::sqrt(d * d + extra * extra) / sd > 2.0) ++falses;
    }
    return counted ? static_cast<double>(falses) / counted : 1.0;
}

std::size_t choose_dimension(const std::vector<double>& x, std::size_t lag, std::size_t theiler, std::size_t max_m) {
    // The smallest m with under 1 % false neighbours. With noise the fraction never gets
    // there; it levels off: then the m at which it stops falling (by less than a fifth), or,
    // once it is below 10 %, by less than half. (Noisy chaos falls slowly from a high level
    // before it levels off low; noise stays high from the start.)
    double prev = 1.0;
    for (std::size_t m = 1; m < max_m; ++m) {
        const double f = false_neighbours(x, m, lag, theiler);
        if (f < 0.01) return m;
        if (m > 1 && (f > 0.8 * prev || (f < 0.1 && f > 0.5 * prev))) return m;
        prev = f;
    }
    return max_m;
}

}  // namespace snake::cls
