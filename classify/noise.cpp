#include "classify/noise.hpp"

#include "classify/embedding.hpp"
#include "classify/knn.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace snake::cls {

namespace {

double standard_deviation(const std::vector<double>& x) {
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    double s = 0;
    for (double v : x) s += (v - mean) * (v - mean);
    return std::sqrt(s / static_cast<double>(x.size()));
}

/// One pass of the simple nonlinear noise reduction with neighbourhood radius eps.
std::vector<double> simple_pass(const std::vector<double>& x, double eps, std::size_t m, std::size_t lag) {
    const Embedding e = embed(x, m, lag);
    std::vector<double> y = x;
    if (e.n < 2) return y;
    Cloud cloud{e.points.data(), e.n, e.m};
    KdTree tree(static_cast<int>(e.m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    const std::size_t mid = (m / 2) * lag;
    std::vector<std::pair<std::size_t, double>> found;
    for (std::size_t i = 0; i < e.n; ++i) {
        found.clear();
        tree.radiusSearch(&e.points[i * m], eps * eps, found, nanoflann::SearchParams(32, 0, false));
        if (found.size() < 3) continue;  // too few neighbours: left as it is
        double s = 0;
        for (const auto& f : found) s += x[f.first + mid];
        y[i + mid] = s / static_cast<double>(found.size());
    }
    return y;
}

}  // namespace

NoiseEstimate estimate_noise(const std::vector<double>& x, std::size_t lag) {
    NoiseEstimate n;
    if (lag < 2 || x.size() < 64) return n;
    const double sd = standard_deviation(x);
    std::vector<double> d = x;
    double best = -1, binomial = 1;
    for (int order = 1; order <= 6; ++order) {
        for (std::size_t i = 0; i + 1 < d.size(); ++i) d[i] = d[i + 1] - d[i];
        d.pop_back();
        binomial = binomial * (2.0 * order - 1) * (2.0 * order) / (static_cast<double>(order) * order);  // C(2d, d)
        double ms = 0;
        for (double v : d) ms += v * v;
        const double s = std::sqrt(ms / static_cast<double>(d.size()) / binomial);
        if (best < 0 || s < best) {
            best = s;
            n.order = order;
        }
    }
    n.estimated = true;
    n.level = best;
    n.relative = sd > 0 ? best / sd : 0;
    return n;
}

NoiseReduction reduce_noise(const std::vector<double>& x, std::size_t lag) {
    NoiseReduction r;
    r.before = estimate_noise(x, lag);
    r.after = r.before;
    r.series = x;
    char buf[160];
    if (!r.before.estimated) {
        r.method = "none (not oversampled: no noise level from the data)";
        return r;
    }
    if (r.before.relative < 1e-3 || r.before.relative > 0.3) {
        std::snprintf(buf, sizeof buf, "none (noise level %.2g of the standard deviation: %s)", r.before.relative,
                      r.before.relative < 1e-3 ? "negligible" : "mostly noise");
        r.method = buf;
        return r;
    }
    // At most the first kMaxReduced samples: each pass searches every sample's neighbourhood
    // (10 s for 10^5 samples), and the exponent needs no more (its references are capped too;
    // measured: 10^5 noisy Lorenz samples gave a worse exponent, -13 %, than 2 x 10^4, -6 %).
    if (r.series.size() > kMaxReduced) r.series.resize(kMaxReduced);
    constexpr std::size_t kCoordinates = 7;
    const std::size_t spacing = std::max<std::size_t>(1, lag / 6);
    for (int pass = 0; pass < 3; ++pass) {
        const double eps = 2.5 * std::sqrt(static_cast<double>(kCoordinates)) * r.after.level;
        r.series = simple_pass(r.series, eps, kCoordinates, spacing);
        r.after = estimate_noise(r.series, lag);
        ++r.passes;
    }
    std::snprintf(buf, sizeof buf,
                  "simple nonlinear noise reduction (Schreiber), %d passes%s: level %.3g -> %.3g of the standard deviation",
                  r.passes, x.size() > kMaxReduced ? (" on the first " + std::to_string(kMaxReduced) + " samples").c_str() : "",
                  r.before.relative, r.after.relative);
    r.method = buf;
    return r;
}

}  // namespace snake::cls
