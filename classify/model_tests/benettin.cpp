#include "classify/model_tests/benettin.hpp"

#include <cmath>
#include <cstdint>

namespace snake {

std::vector<double> random_direction(int n, unsigned long long seed) {
    auto mix = [](std::uint64_t z) {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    };
    std::vector<double> v(static_cast<std::size_t>(n));
    std::uint64_t state = seed * 0x2545f4914f6cdd1dULL + 1;
    for (auto& x : v) {
        const std::uint64_t a = mix(state++), b = mix(state++);
        const double u1 = (static_cast<double>(a >> 11) + 1.0) / 9007199254740993.0;
        const double u2 = static_cast<double>(b >> 11) / 9007199254740992.0;
        x = std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
    const double r = norm2(v);
    for (auto& x : v) x /= r;
    return v;
}

double norm2(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
}

BenettinResult largest_lyapunov(TwinSystem& sys, const BenettinOptions& o) {
    BenettinResult r;
    if (o.transient > 0) sys.advance_reference(o.transient);
    std::vector<double> d = random_direction(sys.dimension(), o.seed);
    for (auto& x : d) x *= o.d0;
    sys.place_twin(*sys.snapshot(), d);
    for (int n = 0; n < o.settle && sys.healthy(); ++n) {
        sys.advance_reference(o.interval);
        sys.advance_twin(o.interval);
        r.simulated += 2 * o.interval;
        d = sys.difference();
        const double dist = norm2(d);
        if (!(dist > 0) || !std::isfinite(dist)) break;
        for (auto& x : d) x *= o.d0 / dist;
        sys.place_twin(*sys.snapshot(), d);
    }
    std::vector<double> growth;  // ln(|d| / d0) per interval
    for (int n = 0; n < o.intervals; ++n) {
        sys.advance_reference(o.interval);
        sys.advance_twin(o.interval);
        r.simulated += 2 * o.interval;
        if (!sys.healthy()) {
            r.healthy = false;
            r.note = "the system failed after " + std::to_string(n) + " intervals";
            break;
        }
        d = sys.difference();
        const double dist = norm2(d);
        if (!(dist > 0) || !std::isfinite(dist)) {
            r.note = dist == 0 ? "the twin fell onto the reference (distance 0)" : "non-finite distance";
            break;
        }
        growth.push_back(std::log(dist / o.d0));
        double sum = 0;
        for (double g : growth) sum += g;
        r.running.push_back(sum / (static_cast<double>(growth.size()) * o.interval));
        for (auto& x : d) x *= o.d0 / dist;
        sys.place_twin(*sys.snapshot(), d);
    }
    r.intervals = static_cast<int>(growth.size());
    if (growth.empty()) return r;
    const auto n = growth.size();
    double sum = 0, half = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sum += growth[i];
        if (i >= n / 2) half += growth[i];
    }
    r.exponent = sum / (static_cast<double>(n) * o.interval);
    r.last_half = half / (static_cast<double>(n - n / 2) * o.interval);
    r.converged = std::fabs(r.last_half - r.exponent) <= o.abs_tolerance + o.rel_tolerance * std::fabs(r.exponent);
    // batch means: the intervals' growths are correlated, batches of many far less
    const std::size_t nb = std::min<std::size_t>(static_cast<std::size_t>(std::max(o.batches, 2)), n);
    if (nb >= 2) {
        const std::size_t len = n / nb;
        std::vector<double> means;
        for (std::size_t b = 0; b < nb; ++b) {
            double s = 0;
            for (std::size_t i = b * len; i < (b + 1) * len; ++i) s += growth[i];
            means.push_back(s / (static_cast<double>(len) * o.interval));
        }
        double m = 0, v = 0;
        for (double x : means) m += x;
        m /= static_cast<double>(nb);
        for (double x : means) v += (x - m) * (x - m);
        v /= static_cast<double>(nb - 1);
        r.uncertainty = std::sqrt(v / static_cast<double>(nb));
    }
    return r;
}

BenettinResult largest_lyapunov(TwinSystem& system, double transient, double interval, int intervals) {
    BenettinOptions o;
    o.transient = transient;
    o.interval = interval;
    o.intervals = intervals;
    return largest_lyapunov(system, o);
}

}  // namespace snake
