#include "classify/embedding/noise.hpp"

#include "classify/embedding/embedding.hpp"
#include "classify/embedding/knn.hpp"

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

/// The embedding dimension of the noise reduction's neighbourhoods.
constexpr std::size_t kCoordinates = 7;

/// A kd-tree of 7-dimensional points, the dimension at compile time (its distance loops
/// unrolled), with leaves of up to 48 points (these radius searches are wide: 10 per leaf
/// made them slower). The neighbourhood sums are the same up to their order.
using KdTree7 = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                                    static_cast<int>(kCoordinates), std::size_t>;

/// Result set of a radius search that keeps only the count and the sum of one coordinate of
/// the points found, in the order the tree finds them (no list of neighbours).
class RadiusMean {
public:
    RadiusMean(double radius2, const double* value, std::size_t offset) : r2_(radius2), value_(value), offset_(offset) {}
    void init() {}
    std::size_t size() const { return count_; }
    bool full() const { return true; }
    bool addPoint(double dist, std::size_t index) {
        if (dist < r2_) {
            sum_ += value_[index + offset_];
            ++count_;
        }
        return true;
    }
    double worstDist() const { return r2_; }
    double sum() const { return sum_; }

private:
    double r2_;
    const double* value_;
    std::size_t offset_;
    double sum_ = 0;
    std::size_t count_ = 0;
};

/// One pass of the simple nonlinear noise reduction with neighbourhood radius eps: the
/// middle coordinate of every delay vector replaced by its mean over the neighbourhood.
std::vector<double> simple_pass(const std::vector<double>& x, double eps, std::size_t lag) {
    constexpr std::size_t m = kCoordinates;
    const Embedding e = embed(x, m, lag);
    std::vector<double> y = x;
    if (e.n < 2) return y;
    Cloud cloud{e.points.data(), e.n, e.m};
    KdTree7 tree(static_cast<int>(m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(48));
    tree.buildIndex();
    const std::size_t mid = (m / 2) * lag;
    for (std::size_t i = 0; i < e.n; ++i) {
        RadiusMean found(eps * eps, x.data(), mid);
        tree.findNeighbors(found, &e.points[i * m], nanoflann::SearchParams(32, 0, false));
        if (found.size() < 3) continue;  // too few neighbours: left as it is
        y[i + mid] = found.sum() / static_cast<double>(found.size());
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
    const std::size_t spacing = std::max<std::size_t>(1, lag / 6);
    for (int pass = 0; pass < 3; ++pass) {
        const double eps = 2.5 * std::sqrt(static_cast<double>(kCoordinates)) * r.after.level;
        r.series = simple_pass(r.series, eps, spacing);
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
