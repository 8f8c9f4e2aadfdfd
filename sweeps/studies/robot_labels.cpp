#include "sweeps/studies/robot_labels.hpp"

#include "classify/embedding/embedding.hpp"
#include "classify/labels/classify.hpp"
#include "classify/labels/label_stages.hpp"
#include "classify/signal/spectrum.hpp"
#include "classify/signal/zero_one.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace snake::cls {

namespace {

double stddev(const std::vector<double>& x) {
    const double m = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    double s = 0;
    for (double v : x) s += (v - m) * (v - m);
    return std::sqrt(s / x.size());
}

}  // namespace

namespace {

/// The lateral signal the 0-1 test and the exponent see.
const std::vector<double>& lateral_of(const std::vector<double>* swing, const std::vector<double>& diff_last) {
    return swing && swing->size() >= 200 ? *swing : diff_last;
}

/// Steps 1-4 (classify_robot_motion); for the residual class also the last car's left-right
/// difference into *diff_out (what the exponent needs when no swing signal is given).
RobotEvidence motion_stages(const std::vector<double>& omega, std::size_t wheels, double dt, const RobotThresholds& th,
                            const std::vector<double>* swing, std::vector<double>* diff_out) {
    RobotEvidence r;
    if (wheels == 0 || omega.size() < 100 * wheels) {
        // never "stationary" for want of data: a train that moves at 40 rad/s over 11 samples is
        // not at rest; the label says the data cannot be labelled
        r.label = RobotLabel::error;
        r.reason = "too few samples: " + std::to_string(wheels ? omega.size() / wheels : 0) + " after the transient, 100 needed";
        return r;
    }
    const std::size_t T = omega.size() / wheels;
    double sum = 0, sum_abs = 0;
    for (double w : omega) {
        sum += w;
        sum_abs += std::fabs(w);
    }
    r.mean_omega = sum / omega.size();
    r.mean_abs_omega = sum_abs / omega.size();
    auto column = [&](std::size_t c) {
        std::vector<double> v(T);
        for (std::size_t t = 0; t < T; ++t) v[t] = omega[t * wheels + c];
        return v;
    };
    const std::vector<double> head = column(0);
    const SpectralSummary hs = summarize(welch(head, dt));
    if (!hs.peaks.empty()) r.dominant_freq = hs.dominant;
    r.spectral_entropy = hs.entropy;
    if (r.mean_abs_omega < th.still_omega) {
        r.label = RobotLabel::stationary;
        r.reason = "mean |omega| below " + std::to_string(th.still_omega) + " rad/s";
        return r;
    }
    if (std::fabs(r.mean_omega) < th.oscillating_ratio * r.mean_abs_omega) {
        r.label = RobotLabel::oscillating;
        r.reason = "omega non-zero with mean near zero (forth-and-back)";
        return r;
    }
    // left-right difference of every car: the lateral swing
    double sync = 0;
    std::vector<double> diff_last;
    for (std::size_t car = 0; car < wheels / 2; ++car) {
        const auto l = column(2 * car), rr = column(2 * car + 1);
        std::vector<double> d(T);
        for (std::size_t t = 0; t < T; ++t) d[t] = l[t] - rr[t];
        sync += stddev(d) / r.mean_abs_omega;
        if (car + 1 == wheels / 2) diff_last = d;
    }
    r.sync = sync / static_cast<double>(wheels / 2);
    if (r.sync < th.sync_ratio) {
        // no swing: the left-right difference is rounding (a line in it is no swing frequency)
        r.label = RobotLabel::straight;
        r.reason = "left and right wheels synchronized (std of their difference " + std::to_string(r.sync) +
                   " of mean |omega|)";
        return r;
    }
    const SpectralSummary ds = summarize(welch(diff_last, dt));
    if (!ds.peaks.empty()) r.swing_freq = ds.dominant;
    if (r.swing_freq > 0) {
        const auto l = column(wheels - 2), rr = column(wheels - 1);
        cross_phase(l, rr, dt, r.swing_freq, &r.swing_phase, nullptr);
    }
    const std::vector<double>& lateral = lateral_of(swing, diff_last);
    const ZeroOneResult z = zero_one_test(lateral, choose_lag(lateral));
    r.k01 = z.K;
    if (ds.line_share >= th.swing_share && z.K < 0.5) {
        r.label = RobotLabel::meandering;
        r.reason = "a regular lateral swing at " + std::to_string(r.swing_freq) + " Hz, left/right phase " +
                   std::to_string(r.swing_phase) + " rad";
        return r;
    }
    r.label = RobotLabel::irregular;
    r.reason = "moving, neither straight nor a regular swing: a broadband lateral swing (K = " + std::to_string(z.K) + ")";
    if (diff_out) *diff_out = std::move(diff_last);
    return r;
}

}  // namespace

RobotEvidence classify_robot_motion(const std::vector<double>& omega, std::size_t wheels, double dt, const RobotThresholds& th,
                                    const std::vector<double>* swing) {
    return motion_stages(omega, wheels, dt, th, swing, nullptr);
}

RobotEvidence classify_robot(const std::vector<double>& omega, std::size_t wheels, double dt, const RobotThresholds& th,
                             const std::vector<double>* swing) {
    std::vector<double> diff_last;
    RobotEvidence r = motion_stages(omega, wheels, dt, th, swing, &diff_last);
    if (r.label != RobotLabel::irregular) return r;
    const std::vector<double>& lateral = lateral_of(swing, diff_last);
    // chaotic only where the swing, as a series, is chaotic: deterministic against its
    // surrogates and with a resolved positive exponent (classify_series, every check of a
    // series' label); a swing of random phase has a steady divergence slope of its own
    Evidence ev;
    std::string refused;
    try {
        ev = classify_series(lateral, dt);
    } catch (const std::invalid_argument& e) {
        refused = e.what();
    }
    if (refused.empty() && ev.label == Label::chaotic) {
        r.label = RobotLabel::chaotic;
        r.lyapunov = ev.exponent;
        r.reason = "broadband lateral swing (K = " + std::to_string(r.k01) + ") with a resolved positive exponent " +
                   std::to_string(ev.exponent) + " +- " + std::to_string(ev.uncertainty) + " 1/s (" +
                   to_string(ev.exponent_method) + ")";
    } else {
        // one coordinate of a many-body flow: chaos not shown by it (the model tests give the exponent)
        r.lyapunov = std::numeric_limits<double>::quiet_NaN();
        r.reason += "; chaos not shown by the data: the swing as a series is " +
                    (refused.empty() ? std::string(to_string(ev.label)) + " (" + ev.reason + ")" : "not labelled (" + refused + ")") +
                    "; the model tests decide";
    }
    return r;
}

}  // namespace snake::cls
