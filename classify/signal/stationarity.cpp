#include "classify/signal/stationarity.hpp"

#include <boost/math/distributions/fisher_f.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snake::cls {

namespace {

struct Moments {
    double mean = 0, log_std = 0, log_rms_frequency = 0;
};

/// The three statistics of x[from, to) (to - from >= 3).
Moments moments(const std::vector<double>& x, std::size_t from, std::size_t to) {
    const double n = static_cast<double>(to - from);
    double m = 0;
    for (std::size_t i = from; i < to; ++i) m += x[i];
    m /= n;
    double v = 0, dv = 0, dm = 0;
    for (std::size_t i = from; i < to; ++i) v += (x[i] - m) * (x[i] - m);
    for (std::size_t i = from + 1; i < to; ++i) dm += x[i] - x[i - 1];
    dm /= n - 1;
    for (std::size_t i = from + 1; i < to; ++i) {
        const double d = x[i] - x[i - 1] - dm;
        dv += d * d;
    }
    v /= n;
    dv /= n - 1;
    // a segment that does not move at all: the smallest positive double's logarithm stands
    // for "nothing" (the test then sees a change where other segments move)
    constexpr double tiny = 1e-300;
    return {m, 0.5 * std::log(std::max(v, tiny)), 0.5 * std::log(std::max(dv, tiny) / std::max(v, tiny))};
}

}  // namespace

Stationarity stationarity_test(const std::vector<double>& x, std::size_t period, double dt) {
    Stationarity r;
    const std::size_t n = x.size();
    const auto half_min = static_cast<std::size_t>(std::ceil(kHalfPeriods * static_cast<double>(std::max<std::size_t>(period, 1))));
    const std::size_t half = std::max<std::size_t>(half_min, 16);
    const std::size_t k = std::min<std::size_t>(16, n / (2 * half));
    char b[300];
    if (k < 8) {
        std::snprintf(b, sizeof b,
                      "not tested: %.3g mean periods, %.0f needed for 8 segments of two halves of %.0f mean periods each",
                      static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(period, 1)), 16 * kHalfPeriods,
                      kHalfPeriods);
        r.note = b;
        return r;
    }
    r.tested = true;
    r.segments = static_cast<int>(k);
    const std::size_t seg = n / k, h = seg / 2;
    std::vector<Moments> a(k), c(k);
    for (std::size_t i = 0; i < k; ++i) {
        a[i] = moments(x, i * seg, i * seg + h);
        c[i] = moments(x, i * seg + h, i * seg + 2 * h);
    }
    const boost::math::fisher_f_distribution<double> dist(static_cast<double>(k - 1), static_cast<double>(k));
    r.threshold = boost::math::quantile(boost::math::complement(dist, kStationarityAlpha / 3));
    const char* names[3] = {"mean", "standard deviation", "RMS frequency"};
    double worst = -1;
    for (int s = 0; s < 3; ++s) {
        const auto pick = [s](const Moments& m) { return s == 0 ? m.mean : s == 1 ? m.log_std : m.log_rms_frequency; };
        std::vector<double> v(k);
        double mean = 0, within = 0;
        for (std::size_t i = 0; i < k; ++i) {
            v[i] = (pick(a[i]) + pick(c[i])) / 2;
            mean += v[i];
            const double d = pick(a[i]) - pick(c[i]);
            within += d * d;
        }
        mean /= static_cast<double>(k);
        double between = 0;
        for (double u : v) between += (u - mean) * (u - mean);
        between /= static_cast<double>(k - 1);
        within /= 4 * static_cast<double>(k);
        // Two segments that agree exactly (a strictly repeating signal cut at its period) are no
        // evidence of change: F is then 0, or 1 if neither varies.
        const double f = within > 0 ? between / within : (between > 0 ? HUGE_VAL : 1.0);
        if (f / r.threshold > worst) {
            worst = f / r.threshold;
            r.f = f;
            r.statistic = names[s];
            // the RMS frequency in cycles per time unit (a sine of frequency f: f)
            const auto shown = [s, dt](double u) { return s == 0 ? u : s == 1 ? std::exp(u) : std::exp(u) / (2 * M_PI * dt); };
            r.first = shown(v.front());
            r.last = shown(v.back());
        }
    }
    r.stationary = !(r.f > r.threshold);
    std::snprintf(b, sizeof b,
                  "%s the %s varies between %d segments %.3g times as much as within them (F(%d, %d) at %.1g: %.3g); from %.4g "
                  "in the first segment to %.4g in the last",
                  r.stationary ? "stationary:" : "not stationary:", r.statistic.c_str(), r.segments, r.f, r.segments - 1,
                  r.segments, kStationarityAlpha / 3, r.threshold, r.first, r.last);
    r.note = b;
    return r;
}

}  // namespace snake::cls
