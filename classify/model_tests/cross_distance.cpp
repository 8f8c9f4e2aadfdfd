#include "classify/model_tests/cross_distance.hpp"

#include <algorithm>
#include <cmath>

namespace snake {

namespace {

// Mean over coordinates of the ensemble correlation of a[p][j] and b[p][j] over p.
double ensemble_correlation(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
    if (a.size() < 3) return 0;
    const std::size_t m = a.front().size();
    const double n = static_cast<double>(a.size());
    double total = 0;
    int used = 0;
    for (std::size_t j = 0; j < m; ++j) {
        double ma = 0, mb = 0;
        for (std::size_t p = 0; p < a.size(); ++p) {
            ma += a[p][j];
            mb += b[p][j];
        }
        ma /= n;
        mb /= n;
        double sab = 0, saa = 0, sbb = 0;
        for (std::size_t p = 0; p < a.size(); ++p) {
            sab += (a[p][j] - ma) * (b[p][j] - mb);
            saa += (a[p][j] - ma) * (a[p][j] - ma);
            sbb += (b[p][j] - mb) * (b[p][j] - mb);
        }
        if (!(saa > 0) || !(sbb > 0)) continue;  // a coordinate that does not vary
        total += sab / std::sqrt(saa * sbb);
        ++used;
    }
    return used ? total / used : 1.0;  // nothing varies: the pairs agree
}

}  // namespace

double horizon_for(double lambda, double delta_min, double shortest, double longest) {
    if (!(lambda > 0)) return longest;
    return std::clamp(2.0 * std::log(1.0 / delta_min) / lambda, shortest, longest);
}

CrossDistanceResult cross_distance_test(TwinSystem& sys, const CrossDistanceOptions& o) {
    CrossDistanceResult r;
    r.deltas = o.deltas;
    std::sort(r.deltas.begin(), r.deltas.end());
    r.horizon = o.horizon;
    if (r.deltas.size() < 2 || o.pairs < 3 || !(o.horizon > 0)) {
        r.note = "needs two deltas, three pairs and a positive horizon";
        r.healthy = false;
        return r;
    }
    if (o.transient > 0) sys.advance_reference(o.transient);
    const std::vector<double> u = random_direction(sys.dimension(), o.seed);
    const std::size_t nd = r.deltas.size();
    std::vector<double> dist_sum(nd, 0.0);
    std::vector<std::vector<double>> ref_obs, twin_obs;  // at the smallest delta
    for (int p = 0; p < o.pairs; ++p) {
        if (p > 0) sys.advance_reference(o.spacing);
        const auto start = sys.snapshot();
        std::vector<std::vector<double>> twins;
        for (std::size_t i = 0; i < nd; ++i) {
            std::vector<double> d = u;
            for (auto& x : d) x *= r.deltas[i];
            sys.place_twin(*start, d);
            sys.advance_twin(o.horizon);
            twins.push_back(sys.observable(true));
        }
        sys.advance_reference(o.horizon);
        r.simulated += (static_cast<double>(nd) + 1) * o.horizon + (p > 0 ? o.spacing : 0);
        if (!sys.healthy()) {
            r.healthy = false;
            r.note = "the system failed at pair " + std::to_string(p);
            return r;
        }
        const std::vector<double> ref = sys.observable(false);
        for (std::size_t i = 0; i < nd; ++i) {
            double s = 0;
            for (std::size_t j = 0; j < ref.size(); ++j) s += (twins[i][j] - ref[j]) * (twins[i][j] - ref[j]);
            dist_sum[i] += std::sqrt(s);
        }
        ref_obs.push_back(ref);
        twin_obs.push_back(twins.front());
        r.pairs = p + 1;
    }
    // nu: least-squares slope of log D against log delta
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < nd; ++i) {
        const double D = dist_sum[i] / r.pairs;
        r.distance.push_back(D);
        const double x = std::log(r.deltas[i]), y = std::log(std::max(D, 1e-300));
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    const double n = static_cast<double>(nd);
    const bool all_zero = std::all_of(r.distance.begin(), r.distance.end(), [](double D) { return D == 0; });
    r.nu = all_zero ? 1.0 : (n * sxy - sx * sy) / (n * sxx - sx * sx);
    if (all_zero) r.note = "every twin fell back onto its reference (a stable state)";
    r.correlation = ensemble_correlation(ref_obs, twin_obs);
    if (r.nu >= o.nu_threshold)
        r.label = "regular";
    else
        r.label = r.correlation >= o.c_threshold ? "partially_predictable" : "strongly_chaotic";
    return r;
}

}  // namespace snake
