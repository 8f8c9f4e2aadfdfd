#include "classify/exponents/jacobians.hpp"

#include "classify/embedding/knn.hpp"
#include "classify/exponents/lyapunov.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snake::cls {

namespace {
constexpr std::size_t kBatches = 10;
constexpr std::size_t kMinMaps = 100;
constexpr double kRidge = 1e-7;  // Tikhonov term, a fraction of the offsets' mean square: a thin neighbourhood stays solvable
/// A kd-tree of an embedding's points, built once for every span measured on it.
struct EmbeddingTree {
    explicit EmbeddingTree(const Embedding& e)
        : cloud{e.points.data(), e.n, e.m}, tree(static_cast<int>(e.m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
        tree.buildIndex();
    }
    Cloud cloud;
    KdTree tree;
};

/// No maps yet: the span and the neighbour count of the fits.
JacobianSpectrum no_maps(const Embedding& e, std::size_t span, std::size_t neighbours) {
    JacobianSpectrum s;
    s.span = span;
    s.neighbours = neighbours ? neighbours : 2 * e.m + 2;
    return s;
}

bool measurable(const Embedding& e, std::size_t span) { return e.m > 0 && span > 0 && e.n > span + 1; }

/// jacobian_spectrum with the embedding's tree given (measurable(e, span)).
JacobianSpectrum spectrum_on(const Embedding& e, const KdTree& tree, double dt, std::size_t span, std::size_t theiler,
                             std::size_t neighbours, std::size_t max_maps) {
    JacobianSpectrum s = no_maps(e, span, neighbours);
    const std::size_t m = e.m;
    const auto index = [](std::size_t v) { return static_cast<Eigen::Index>(v); };
    const std::size_t usable = e.n - span;  // points whose image exists
    Eigen::MatrixXd q = Eigen::MatrixXd::Identity(index(m), index(m));
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(index(m));
    std::vector<double> first;  // ln R_11 of each map, for the batch means
    Eigen::MatrixXd x, y;
    const double* p = e.points.data();
    for (std::size_t i = 0; i < usable && first.size() < max_maps; i += span) {
        // extra candidates: a neighbour without an image is dropped
        TheilerKNearest nn(i, theiler, s.neighbours + 4);
        tree.findNeighbors(nn, &p[i * m], nanoflann::SearchParams());
        std::vector<std::size_t> near;
        for (std::size_t j : nn.indices())
            if (j < usable && near.size() < s.neighbours) near.push_back(j);
        if (near.size() < m + 1) continue;  // the path goes on; this step's map is skipped
        const std::size_t k = near.size();
        x.resize(index(k), index(m));
        y.resize(index(k), index(m));
        for (std::size_t r = 0; r < k; ++r)
            for (std::size_t c = 0; c < m; ++c) {
                x(index(r), index(c)) = p[near[r] * m + c] - p[i * m + c];
                y(index(r), index(c)) = p[(near[r] + span) * m + c] - p[(i + span) * m + c];
            }
        // y = x J^T by ridge least squares
        Eigen::MatrixXd normal = x.transpose() * x;
        normal.diagonal().array() += kRidge * normal.trace() / static_cast<double>(m);
        const Eigen::MatrixXd jacobian = normal.ldlt().solve(x.transpose() * y).transpose();
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(jacobian * q);
        q = qr.householderQ() * Eigen::MatrixXd::Identity(index(m), index(m));
        const Eigen::MatrixXd& r = qr.matrixQR();
        for (std::size_t c = 0; c < m; ++c) {
            const double d = r(index(c), index(c));
            if (d < 0) q.col(index(c)) *= -1;  // R's diagonal made positive
            const double l = std::log(std::max(std::fabs(d), 1e-300));
            sum(index(c)) += l;
            if (c == 0) first.push_back(l);
        }
    }
    s.maps = first.size();
    if (!s.maps) return s;
    const double time = static_cast<double>(s.maps * span) * dt;
    for (std::size_t c = 0; c < m; ++c) s.exponents.push_back(sum(index(c)) / time);
    if (s.maps >= 2 * kBatches) {
        const std::size_t per = s.maps / kBatches;
        double mean = 0, sq = 0;
        for (std::size_t b = 0; b < kBatches; ++b) {
            double t = 0;
            for (std::size_t j = b * per; j < (b + 1) * per; ++j) t += first[j];
            const double v = t / (static_cast<double>(per * span) * dt);
            mean += v;
            sq += v * v;
        }
        mean /= kBatches;
        const double var = std::max(0.0, sq / kBatches - mean * mean);
        s.error = std::sqrt(var / (kBatches - 1));
    }
    return s;
}

}  // namespace

JacobianSpectrum jacobian_spectrum(const Embedding& e, double dt, std::size_t span, std::size_t theiler, std::size_t neighbours,
                                   std::size_t max_maps) {
    if (!measurable(e, span)) return no_maps(e, span, neighbours);
    const EmbeddingTree t(e);
    return spectrum_on(e, t.tree, dt, span, theiler, neighbours, max_maps);
}

JacobianExponent flow_jacobian_exponent(const Embedding& e, double dt, std::size_t theiler) {
    using Status = JacobianExponent::Status;
    JacobianExponent r;
    r.dimension = e.m;
    char b[320];
    if (e.lag < 2) {
        r.note = "not tried: lag 1 (a map, or a flow sampled coarsely: its delay vector is modelled as a map's state)";
        return r;
    }
    if (e.m < 3) {
        r.status = Status::too_few_coordinates;
        r.note = "not tried: " + std::to_string(e.m) + " delay coordinates (a chaotic flow needs at least 3)";
        return r;
    }
    const std::size_t half = std::max<std::size_t>(1, e.lag / 2);
    if (measurable(e, e.lag)) {  // one tree for both spans
        const EmbeddingTree t(e);
        r.at_lag = spectrum_on(e, t.tree, dt, e.lag, theiler, 0, kMaxJacobianMaps);
        r.at_half_lag = spectrum_on(e, t.tree, dt, half, theiler, 0, kMaxJacobianMaps);
    } else {
        r.at_lag = no_maps(e, e.lag, 0);
        r.at_half_lag = no_maps(e, half, 0);
    }
    if (r.at_lag.maps < kMinMaps || r.at_half_lag.maps < kMinMaps) {
        r.status = Status::too_few_maps;
        std::snprintf(b, sizeof b, "not used: %zu and %zu local maps (at least %zu needed)", r.at_lag.maps, r.at_half_lag.maps,
                      kMinMaps);
        r.note = b;
        return r;
    }
    const double l1 = r.at_lag.exponents[0], l2 = r.at_lag.exponents[1];
    const double t1 = r.at_half_lag.exponents[0], t2 = r.at_half_lag.exponents[1];
    r.exponent = l1;
    r.uncertainty = std::max(r.at_lag.error, std::fabs(l1 - t1) / 2);
    std::snprintf(b, sizeof b, "largest %.4g and %.4g, second %.3g and %.3g per time unit over %zu and %zu samples (%zu and %zu maps)",
                  l1, t1, l2, t2, r.at_lag.span, r.at_half_lag.span, r.at_lag.maps, r.at_half_lag.maps);
    const std::string values = b;
    if (!(l1 > 0) || !(t1 > 0)) {
        r.status = Status::not_positive;
        r.note = "not used: the largest is not positive (" + values + ")";
    } else if (std::fabs(l2) > kZeroExponentTolerance * l1 || std::fabs(t2) > kZeroExponentTolerance * t1) {
        r.status = Status::no_zero_exponent;
        std::snprintf(b, sizeof b, "not used: no zero exponent (the flow's direction) within %.0f %% of the largest: ",
                      100 * kZeroExponentTolerance);
        r.note = b + values;
    } else if (std::fabs(l1 / t1 - 1) > kMaxSpanDrift) {
        r.status = Status::span_dependent;
        std::snprintf(b, sizeof b, "not used: the largest depends on the span by more than %.0f %%: ", 100 * kMaxSpanDrift);
        r.note = b + values;
    } else {
        r.status = Status::accepted;
        r.note = "accepted: " + values;
    }
    return r;
}

JacobianExponent local_maps_exponent(const std::vector<double>& x, double dt, std::size_t lag, std::size_t dimension) {
    JacobianExponent first;
    const std::size_t period = mean_period(x);
    for (std::size_t k = 0; k < kLocalMapDimensions; ++k) {
        const std::size_t m = dimension + k;
        JacobianExponent r = flow_jacobian_exponent(embed(x, m, lag), dt, theiler_window(period, x.size(), lag, m));
        if (r.status == JacobianExponent::Status::not_tried) return r;
        if (k == 0) first = r;
        if (r.accepted()) {
            if (k > 0) r.note += "; in " + std::to_string(m) + " delays (in " + std::to_string(dimension) + ": " + first.note + ")";
            return r;
        }
        if (k > 0) first.note += "; in " + std::to_string(m) + " delays: " + r.note;
    }
    return first;
}

}  // namespace snake::cls
