#include "classify/exponents/lyapunov.hpp"

#include "classify/embedding/knn.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace snake::cls {

namespace {

constexpr std::size_t kMaxSteps = 2000;  // the longest divergence curve (samples)
constexpr std::size_t kKantzNeighbours = 64;  // neighbours per reference in Kantz's average, the closest

struct Line {
    double slope = 0, intercept = 0, r2 = 0, slope_se = 0;
};

Line fit(const std::vector<double>& x, const std::vector<double>& y, std::size_t a, std::size_t b) {
    Line l;
    const double n = static_cast<double>(b - a + 1);
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = a; i <= b; ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
        syy += y[i] * y[i];
    }
    const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
    if (vx <= 0) return l;
    l.slope = cxy / vx;
    l.intercept = (sy - l.slope * sx) / n;
    l.r2 = vy > 0 ? cxy * cxy / (vx * vy) : 1.0;
    const double resid = std::max(0.0, vy - l.slope * cxy);
    l.slope_se = n > 2 ? std::sqrt(resid / (n - 2) / vx) : 0;
    return l;
}

}  // namespace

std::size_t mean_period(const std::vector<double>& x) {
    // Crossings of the mean with hysteresis (a Schmitt trigger at +- a quarter of the standard
    // deviation): measurement noise does not add crossings of its own, which would make the
    // period, and with it the Theiler window and the divergence curve, far too short.
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    double var = 0;
    for (double v : x) var += (v - mean) * (v - mean);
    const double h = 0.25 * std::sqrt(var / static_cast<double>(x.size()));
    std::size_t crossings = 0;
    int side = 0;  // -1 below mean - h, +1 above mean + h
    for (double v : x) {
        const int now = v > mean + h ? 1 : v < mean - h ? -1 : side;
        if (side != 0 && now != side) ++crossings;
        side = now;
    }
    return crossings > 1 ? 2 * x.size() / crossings : x.size();
}

double fit_scaling_region(DivergenceCurve& c, double* slope_error) {
    const auto& y = c.mean_log;
    const std::size_t n = y.size();
    if (n < 3) return 0;
    // Saturation: the plateau level is the mean of the last third; the region must end
    // before the curve has risen through 80 % of its total rise.
    const double y0 = y.front();
    double plateau = 0;
    for (std::size_t i = 2 * n / 3; i < n; ++i) plateau += y[i];
    plateau /= static_cast<double>(n - 2 * n / 3);
    const double rise = plateau - y0;
    std::size_t end = n - 1;
    if (rise > 0)
        for (std::size_t i = 0; i < n; ++i)
            if (y[i] > y0 + 0.8 * rise) {
                end = i;
                break;
            }
    end = std::max<std::size_t>(end, 2);
    // Candidate windows inside [0, end]: longest with R^2 >= 0.99 (at least 3 points);
    // ties broken by the larger slope (the early exponential part, before the bend).
    double best_score = -1, best_slope = 0, best_se = 0;
    for (std::size_t a = 0; a + 2 <= end; ++a)
        for (std::size_t b = a + 2; b <= end; ++b) {
            const Line l = fit(c.steps, y, a, b);
            if (l.r2 < 0.99 || l.slope <= 0) continue;
            const double score = static_cast<double>(b - a) + 1e-3 * l.slope;
            if (score > best_score) {
                best_score = score;
                best_slope = l.slope;
                best_se = l.slope_se;
                c.fit_first = a;
                c.fit_last = b;
            }
        }
    if (best_score < 0) {  // no straight stretch: the overall slope up to saturation
        const Line l = fit(c.steps, y, 0, end);
        c.fit_first = 0;
        c.fit_last = end;
        best_slope = l.slope;
        best_se = l.slope_se;
    }
    if (slope_error) *slope_error = best_se;
    return best_slope;
}

std::size_t theiler_window(std::size_t period, std::size_t n, std::size_t lag, std::size_t dimension) {
    return std::max<std::size_t>(lag * dimension, std::min<std::size_t>(period, n / 20));
}

LyapunovResult largest_lyapunov(const std::vector<double>& x, double dt, const LyapunovOptions& opt) {
    const std::size_t lag = opt.lag ? opt.lag : choose_lag(x);
    const std::size_t period = mean_period(x);
    const std::size_t dimension =
        opt.dimension ? opt.dimension
                      : std::max(choose_dimension(x, lag, std::max<std::size_t>(lag, 1)), lag > 1 ? kMinFlowDimension : std::size_t{1});
    const std::size_t theiler = opt.theiler ? opt.theiler : theiler_window(period, x.size(), lag, dimension);
    std::size_t steps = opt.max_steps;
    if (!steps) steps = std::max<std::size_t>(3 * period, 10 * lag);
    const Embedding e = embed(x, dimension, lag);
    LyapunovResult r = opt.max_steps ? divergence_exponent(e, dt, theiler, steps, opt.max_references, opt.kantz)
                                     : saturated_divergence_exponent(e, dt, theiler, steps, opt.max_references, opt.kantz);
    r.lag = lag;
    r.dimension = dimension;
    return r;
}

std::string unresolved_reason(const LyapunovResult& r) {
    if (r.resolved()) return {};
    if (!r.ok) return "not resolved: " + (r.note.empty() ? std::string("no divergence curve") : r.note);
    char b[240];
    if (r.range < kMinDivergenceRange)
        std::snprintf(b, sizeof b,
                      "not resolved: the nearest neighbours are only %.3g times closer than unrelated points (at least 10 needed "
                      "for a scaling region below saturation)",
                      std::exp(r.range));
    else if (r.range > kMaxDivergenceRange)
        std::snprintf(b, sizeof b,
                      "not resolved: the nearest neighbours are %.3g times closer than unrelated points: the series revisits "
                      "its states to rounding (a periodic orbit), and the divergence from there measures rounding, not an exponent",
                      std::exp(r.range));
    else
        std::snprintf(b, sizeof b,
                      "not resolved: the slope depends on the embedding (%.4g per time unit with %zu coordinates, %.4g with %zu)",
                      r.exponent, r.dimension, r.check_exponent, r.check_dimension);
    return b;
}

void check_dimension(LyapunovResult& r, const std::vector<double>& x, double dt, LyapunovOptions opt) {
    opt.lag = r.lag;
    opt.dimension = r.dimension + 2;
    opt.theiler = r.theiler;
    opt.max_references = std::min<std::size_t>(opt.max_references, kCheckReferences);
    opt.kantz = false;  // only Rosenstein's slope is compared
    const LyapunovResult more = largest_lyapunov(x, dt, opt);
    r.check_dimension = opt.dimension;
    r.check_exponent = more.ok ? more.exponent : std::numeric_limits<double>::quiet_NaN();
}

bool plateau_dimension(LyapunovResult& r, const std::vector<double>& x, double dt, LyapunovOptions opt) {
    if (!r.ok || r.resolved() || !std::isfinite(r.check_exponent)) return false;
    opt.lag = r.lag;
    opt.theiler = r.theiler;
    opt.max_references = std::min<std::size_t>(opt.max_references, kCheckReferences);
    opt.kantz = false;
    std::vector<LyapunovResult> at;  // at[i]: r.dimension + 1 + i delays
    for (std::size_t extra = 1; extra <= 4; ++extra) {
        if (extra == 2) {  // check_dimension's own
            LyapunovResult c;
            c.ok = true;
            c.exponent = r.check_exponent;
            c.dimension = r.check_dimension;
            at.push_back(c);
            continue;
        }
        opt.dimension = r.dimension + extra;
        at.push_back(largest_lyapunov(x, dt, opt));
    }
    for (std::size_t i = 0; i + 2 < at.size(); ++i) {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        bool ok = true;
        for (std::size_t j = i; j < i + 3; ++j) {
            ok = ok && at[j].ok && at[j].exponent > 0;
            lo = std::min(lo, at[j].exponent);
            hi = std::max(hi, at[j].exponent);
        }
        if (!ok || hi > (1 + kPlateauSpread) * lo) continue;
        const LyapunovResult& mid = at[i + 1];
        r.plateau_from = r.dimension;
        r.exponent = mid.exponent;
        r.uncertainty = std::max(mid.uncertainty, (hi - lo) / 2);
        r.dimension = r.plateau_from + 2 + i;
        r.check_exponent = at[i + 2].exponent;
        r.check_dimension = r.dimension + 1;
        return true;
    }
    return false;
}

bool divergence_saturated(const DivergenceCurve& c) {
    return c.mean_log.empty() || c.mean_log.back() >= c.random_level - 1.0;
}

LyapunovResult saturated_divergence_exponent(const Embedding& e, double dt, std::size_t theiler, std::size_t steps,
                                             std::size_t max_references, bool kantz) {
    const std::size_t cap = std::min<std::size_t>(kMaxSteps, e.n / 10);
    steps = std::min<std::size_t>(steps, 400);  // first at most 400 samples; longer only if it has not levelled off
    LyapunovResult r = divergence_exponent(e, dt, theiler, steps, max_references, kantz);
    while (r.ok && !divergence_saturated(r.rosenstein) && steps < cap) {
        steps = std::min(cap, 2 * std::max<std::size_t>(steps, 12));
        r = divergence_exponent(e, dt, theiler, steps, max_references, kantz);
    }
    return r;
}

namespace {

// The parts of divergence_exponent: the saturation level, the two divergence curves (sums of
// log distances per step), their means, the fit with its uncertainty.

/// Euclidean distance of delay vectors i and j.
double vector_distance(const Embedding& e, std::size_t i, std::size_t j) {
    double d = 0;
    for (std::size_t k = 0; k < e.m; ++k) {
        const double v = e.points[i * e.m + k] - e.points[j * e.m + k];
        d += v * v;
    }
    return std::sqrt(d);
}

/// The saturation level: the mean log distance of pairs half the series apart.
double random_level(const Embedding& e) {
    double s = 0;
    std::size_t m = 0;
    const std::size_t half = e.n / 2, pstride = std::max<std::size_t>(1, half / 2000);
    for (std::size_t i = 0; i + half < e.n; i += pstride) {
        const double d = vector_distance(e, i, i + half);
        if (d > 0) {
            s += std::log(d);
            ++m;
        }
    }
    return m ? s / static_cast<double>(m) : 0;
}

/// Per step k, the sum of log distances and their count over references.
struct CurveSums {
    std::vector<double> sum;
    std::vector<std::size_t> count;
    explicit CurveSums(std::size_t steps) : sum(steps + 1, 0.0), count(steps + 1, 0) {}
};

/// Rosenstein: each reference (every `stride`-th of the first `usable`) with its nearest
/// neighbour outside the Theiler window; returns the nearest-neighbour distances.
std::vector<double> rosenstein_sums(const Embedding& e, KdTree& tree, std::size_t theiler, std::size_t steps,
                                    std::size_t usable, std::size_t stride, CurveSums& out) {
    std::vector<double> nn_dist;
    for (std::size_t i = 0; i < usable; i += stride) {
        TheilerNearest nn(i, theiler);
        tree.findNeighbors(nn, &e.points[i * e.m], nanoflann::SearchParams());
        if (!nn.size() || nn.index() >= usable || nn.dist2() <= 0) continue;
        nn_dist.push_back(std::sqrt(nn.dist2()));
        const std::size_t j = nn.index();
        for (std::size_t k = 0; k <= steps; ++k) {
            const double d = vector_distance(e, i + k, j + k);
            if (d > 0) {
                out.sum[k] += std::log(d);
                ++out.count[k];
            }
        }
    }
    return nn_dist;
}

/// Kantz: the mean distance to all neighbours within eps of the reference (eps: twice the
/// median nearest-neighbour distance; at most the closest kKantzNeighbours: in a
/// high-dimensional embedding the ball holds a good part of the series, and every member
/// costs a pass over the curve), its log averaged over references.
void kantz_sums(const Embedding& e, KdTree& tree, std::size_t theiler, std::size_t steps, std::size_t usable,
                std::size_t stride, std::vector<double> nn_dist, CurveSums& out) {
    std::sort(nn_dist.begin(), nn_dist.end());
    const double eps = nn_dist[nn_dist.size() / 2] * 2;
    std::vector<std::pair<std::size_t, double>> found;
    std::vector<std::pair<double, std::size_t>> within;
    std::vector<double> s(steps + 1);
    const std::size_t kstride = std::max<std::size_t>(stride, usable / 4000);
    for (std::size_t i = 0; i < usable; i += kstride) {
        found.clear();
        tree.radiusSearch(&e.points[i * e.m], eps * eps, found, nanoflann::SearchParams(32, 0, false));
        within.clear();
        for (const auto& [j, d2] : found) {
            const std::size_t gap = j > i ? j - i : i - j;
            if (gap > theiler && j < usable) within.emplace_back(d2, j);
        }
        if (within.empty()) continue;
        if (within.size() > kKantzNeighbours) {
            std::nth_element(within.begin(), within.begin() + kKantzNeighbours, within.end());
            within.resize(kKantzNeighbours);
        }
        // neighbour by neighbour along its trajectory (consecutive rows of the embedding, not a
        // jump to another neighbour's row at every step); each step's sum in the same order as
        // before (the neighbours' order), so the same numbers
        std::fill(s.begin(), s.end(), 0.0);
        for (const auto& w : within)
            for (std::size_t k = 0; k <= steps; ++k) s[k] += vector_distance(e, i + k, w.second + k);
        for (std::size_t k = 0; k <= steps; ++k) {
            s[k] /= static_cast<double>(within.size());
            if (s[k] > 0) {
                out.sum[k] += std::log(s[k]);
                ++out.count[k];
            }
        }
    }
}

/// The curve's mean log distance at the steps that have one.
void mean_curve(const CurveSums& sums, DivergenceCurve& c) {
    for (std::size_t k = 0; k < sums.sum.size(); ++k)
        if (sums.count[k]) {
            c.steps.push_back(static_cast<double>(k));
            c.mean_log.push_back(sums.sum[k] / sums.count[k]);
        }
}

/// The exponent from the Rosenstein curve's scaling region; its uncertainty: the fit's
/// standard error, and how far the slopes of the region's two halves are from it. The Kantz
/// curve's own exponent beside it.
void fit_exponent(double dt, LyapunovResult& r) {
    r.range = r.rosenstein.random_level - r.rosenstein.mean_log.front();
    double se = 0;
    const double slope = fit_scaling_region(r.rosenstein, &se);
    r.exponent = slope / dt;
    double spread = se;
    const std::size_t a = r.rosenstein.fit_first, b = r.rosenstein.fit_last, m = (a + b) / 2;
    if (m - a >= 2 && b - m >= 2) {
        const DivergenceCurve& c = r.rosenstein;
        const Line l1 = fit(c.steps, c.mean_log, a, m), l2 = fit(c.steps, c.mean_log, m, b);
        spread = std::max({spread, std::fabs(l1.slope - slope), std::fabs(l2.slope - slope)});
    }
    if (r.kantz.steps.size() >= 3) {
        DivergenceCurve kc = r.kantz;
        r.kantz_exponent = fit_scaling_region(kc, nullptr) / dt;
        r.kantz = kc;
    }
    r.uncertainty = spread / dt;
}

}  // namespace

LyapunovResult divergence_exponent(const Embedding& e, double dt, std::size_t theiler, std::size_t steps,
                                   std::size_t max_references, bool kantz) {
    LyapunovResult r;
    r.lag = e.lag;
    r.dimension = e.m;
    r.theiler = theiler;
    if (e.n < 2 * theiler + 50) {
        r.status = LyapunovResult::Status::too_few_points;
        r.note = "too few points for the embedding (" + std::to_string(e.n) + " delay vectors, Theiler window " +
                 std::to_string(theiler) + ")";
        return r;
    }
    steps = std::clamp<std::size_t>(steps, 12, std::max<std::size_t>(12, std::min<std::size_t>(kMaxSteps, e.n / 10)));
    Cloud cloud{e.points.data(), e.n, e.m};
    KdTree tree(static_cast<int>(e.m), cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    const std::size_t usable = e.n - steps;
    const std::size_t stride = std::max<std::size_t>(1, usable / std::max<std::size_t>(1, max_references));
    r.rosenstein.random_level = random_level(e);
    r.kantz.random_level = r.rosenstein.random_level;
    CurveSums rosenstein(steps), kantz_curve(steps);
    const std::vector<double> nn_dist = rosenstein_sums(e, tree, theiler, steps, usable, stride, rosenstein);
    if (kantz && !nn_dist.empty()) kantz_sums(e, tree, theiler, steps, usable, stride, nn_dist, kantz_curve);
    mean_curve(rosenstein, r.rosenstein);
    mean_curve(kantz_curve, r.kantz);
    if (r.rosenstein.steps.size() < 3) {
        r.status = LyapunovResult::Status::no_neighbours;
        r.note = "no neighbours outside the Theiler window";
        return r;
    }
    fit_exponent(dt, r);
    r.ok = true;
    r.status = LyapunovResult::Status::ok;
    return r;
}

}  // namespace snake::cls
