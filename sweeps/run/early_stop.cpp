#include "sweeps/run/early_stop.hpp"

#include "sweeps/file/label_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace snake {

namespace {

/// The values as the file keeps them (float32), so that the check sees what `classify` will.
double stored(double v) { return static_cast<double>(static_cast<float>(v)); }

/// The samples [i0, i1) with from <= t <= to.
std::pair<std::size_t, std::size_t> samples_between(const std::vector<double>& t, double from, double to) {
    const auto i0 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), from - 1e-12) - t.begin());
    const auto i1 = static_cast<std::size_t>(std::upper_bound(t.begin() + static_cast<long>(i0), t.end(), to + 1e-12) - t.begin());
    return {i0, i1};
}

/// Motion evidence of the samples with from <= t <= to.
cls::RobotEvidence block_evidence(const RunRecord& r, double from, double to, const cls::RobotThresholds& th) {
    const std::size_t W = static_cast<std::size_t>(r.wheels), J = static_cast<std::size_t>(r.joints);
    const auto [i0, i1] = samples_between(r.t, from, to);
    std::vector<double> t(r.t.begin() + static_cast<long>(i0), r.t.begin() + static_cast<long>(i1));
    std::vector<double> omega, yaw;
    omega.reserve((i1 - i0) * W);
    for (std::size_t k = i0 * W; k < i1 * W; ++k) omega.push_back(stored(r.omega[k]));
    for (std::size_t k = i0 * J; k < i1 * J; ++k) yaw.push_back(stored(r.joint_yaw[k]));
    return robot_evidence(t, omega, W, yaw, J, from, th, true);
}

bool regular(cls::RobotLabel l) {
    return l == cls::RobotLabel::stationary || l == cls::RobotLabel::oscillating || l == cls::RobotLabel::straight ||
           l == cls::RobotLabel::meandering;
}

/// What the rule compares between blocks, each a Hann-weighted mean over the block (a taper,
/// so that a block's share of a period of the motion is not read as a change), with the floor
/// each is measured against: mean omega, mean |omega| (rad/s), planar speed and net speed
/// (|mean velocity|) of the centre of mass (m/s, from its differences); on a slope also the
/// velocity up the slope and along x and y.
std::vector<std::pair<double, double>> tapered_means(const RunRecord& r, double from, double to, const EarlyStopRule& rule) {
    const std::size_t W = static_cast<std::size_t>(r.wheels);
    const auto [i0, end] = samples_between(r.t, from, to);
    const std::size_t i1 = end > i0 ? end - 1 : i0;  // the last sample of the block
    double sw = 0, om = 0, ab = 0, vs = 0, sp = 0, vx = 0, vy = 0;
    const double n = static_cast<double>(i1 - i0);
    for (std::size_t i = i0; i < i1; ++i) {  // sample i and the centre of mass's step to i + 1
        const double w = n > 0 ? std::pow(std::sin(M_PI * (static_cast<double>(i - i0) + 0.5) / n), 2) : 1;
        double o = 0, a = 0;
        for (std::size_t k = 0; k < W; ++k) {
            o += r.omega[i * W + k];
            a += std::fabs(r.omega[i * W + k]);
        }
        const double h = r.t[i + 1] - r.t[i];
        const double dx = (r.com[3 * (i + 1)] - r.com[3 * i]) / h, dy = (r.com[3 * (i + 1) + 1] - r.com[3 * i + 1]) / h;
        sw += w;
        om += w * o / static_cast<double>(W);
        ab += w * a / static_cast<double>(W);
        vs += w * (i < r.v_slope.size() ? r.v_slope[i] : 0.0);
        sp += w * std::hypot(dx, dy);
        vx += w * dx;
        vy += w * dy;
    }
    if (sw <= 0) sw = 1;
    std::vector<std::pair<double, double>> m = {{om / sw, rule.omega_floor}, {ab / sw, rule.omega_floor},
                                                {sp / sw, rule.speed_floor}, {std::hypot(vx, vy) / sw, rule.speed_floor}};
    if (!rule.heading_free)  // on a slope the direction is physics: up, down or across
        for (double d : {vs, vx, vy}) m.push_back({d / sw, rule.speed_floor});
    return m;
}

}  // namespace

EarlyStopRule early_stop_rule(const SimSpec& spec) {
    EarlyStopRule rule;
    const NumericsSpec& n = spec.numerics;
    // where the arena has objects, where the train is matters: it may meet one later
    if (!n.early_stop || !spec.arena.walls.empty() || !spec.arena.boxes.empty() || !spec.arena.ramps.empty()) return rule;
    rule.heading_free = spec.arena.slope == 0;
    const double window = n.duration - n.transient;
    const double block = std::max({window / 6, kMinSettleBlock, kMinSettleSamples / n.record_rate});
    rule.earliest = std::max(rule.blocks * block, n.transient / 2);
    if (rule.earliest >= n.duration) return rule;  // it could not stop before its end
    rule.block = block;
    rule.check_every = block / 4;
    return rule;
}

SettleVerdict settle_check(const RunRecord& r, const EarlyStopRule& rule, const cls::RobotThresholds& th) {
    SettleVerdict v;
    if (rule.block <= 0 || r.t.empty()) return v;
    const double end = r.t.back(), from = end - rule.blocks * rule.block;
    if (end < rule.earliest - 1e-9 || from < r.t.front() - 1e-9) return v;
    // the means first (a pass over the samples); the labels (spectra, the 0-1 test) only for
    // a run whose means agree: the same verdict, a fraction of the cost on runs that move on
    const std::vector<std::pair<double, double>> reference = tapered_means(r, from, end, rule);
    std::vector<std::vector<std::pair<double, double>>> stats;
    for (int b = 0; b < rule.blocks; ++b)
        stats.push_back(tapered_means(r, from + b * rule.block, from + (b + 1) * rule.block, rule));
    for (std::size_t k = 0; k < reference.size(); ++k) {
        const double scale = std::max(std::fabs(reference[k].first), reference[k].second);
        double lo = stats[0][k].first, hi = lo;
        for (const auto& s : stats) {
            lo = std::min(lo, s[k].first);
            hi = std::max(hi, s[k].first);
        }
        if (!(hi - lo <= rule.tolerance * scale)) return v;
    }
    const cls::RobotEvidence whole = block_evidence(r, from, end, th);
    if (!regular(whole.label)) return v;
    std::vector<double> freqs;
    for (int b = 0; b < rule.blocks; ++b) {
        const cls::RobotEvidence e = block_evidence(r, from + b * rule.block, from + (b + 1) * rule.block, th);
        if (e.label != whole.label) return v;
        freqs.push_back(e.swing_freq);
    }
    if (whole.label == cls::RobotLabel::meandering) {
        const auto [lo, hi] = std::minmax_element(freqs.begin(), freqs.end());
        if (!(std::isfinite(*lo) && std::isfinite(*hi) && *hi - *lo <= 1.0 / rule.block)) return v;
    }
    v.settled = true;
    v.from = from;
    v.reason = std::string("settled: ") + cls::to_string(whole.label);
    return v;
}

RunControl early_stop_control(const SimSpec& spec) {
    RunControl c;
    const EarlyStopRule rule = early_stop_rule(spec);
    if (rule.block <= 0) return c;
    c.check_every = rule.check_every;
    c.settled = [rule](const RunRecord& so_far) { return settle_check(so_far, rule); };
    return c;
}

}  // namespace snake
