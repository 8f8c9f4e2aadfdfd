// The early stop's rule (sweeps/run/early_stop.hpp) on records made by hand, where the truth
// is known, and on simulated runs against the same runs at full length.
#include "sweeps/run/early_stop.hpp"

#include "engine/simulation.hpp"
#include "sweeps/file/label_sweep.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

using snake::RunRecord;

namespace {

/// A one-car record at 50 Hz over `seconds`, its wheel rates from `left` and `right`.
RunRecord hand_record(double seconds, const std::function<double(double)>& left, const std::function<double(double)>& right) {
    RunRecord r;
    r.wheels = 2;
    r.joints = 0;
    for (int i = 0; i <= static_cast<int>(seconds * 50); ++i) {
        const double t = i / 50.0;
        r.t.push_back(t);
        r.omega.push_back(left(t));
        r.omega.push_back(right(t));
        for (double c : {0.1 * t, 0.0, 0.0}) r.com.push_back(c);
    }
    return r;
}

snake::SettleVerdict check(const RunRecord& r, const snake::EarlyStopRule& rule) {
    return snake::settle_check(snake::RunSoFar{r}, rule);
}

snake::EarlyStopRule rule_of(double duration, double transient) {
    snake::SimSpec s;
    s.numerics.duration = duration;
    s.numerics.transient = transient;
    s.numerics.record_rate = 50;
    s.numerics.early_stop = true;
    return snake::early_stop_rule(s);
}

}  // namespace

TEST_CASE("the rule's blocks: a sixth of the statistics window, at least 10 s and 256 samples, from half the transient on; none when off or too short",
          "[sweeps][early_stop]") {
    const snake::EarlyStopRule r = rule_of(300, 200);
    CHECK(r.block == Approx(100.0 / 6));
    CHECK(r.check_every == Approx(100.0 / 24));
    CHECK(r.earliest == Approx(100.0));              // half the transient (four blocks: 66.7 s)
    CHECK(rule_of(300, 270).block == Approx(10.0));  // the floor
    CHECK(rule_of(300, 60).earliest == Approx(4 * 40.0));
    CHECK(rule_of(35, 10).block == 0);               // four blocks would not end before the duration
    snake::SimSpec off;
    off.numerics.duration = 300;
    off.numerics.transient = 200;
    CHECK(snake::early_stop_rule(off).block == 0);   // early_stop is false unless asked for
    CHECK(!snake::early_stop_control(off).settled);
}

TEST_CASE("a steady straight run settles; the same run drifting by 2 % over its blocks does not",
          "[sweeps][early_stop]") {
    const snake::EarlyStopRule rule = rule_of(300, 200);
    const RunRecord steady = hand_record(120, [](double) { return 5.0; }, [](double) { return 5.0; });
    const snake::SettleVerdict v = check(steady, rule);
    CHECK(v.settled);
    CHECK(v.reason == "settled: straight");
    CHECK(v.from == Approx(120 - 4 * rule.block));
    // a wheel rate that creeps up by 2 % per 100 s: still drifting (0.33 % over a block)
    const RunRecord drifting = hand_record(120, [](double t) { return 5.0 * (1 + 0.02 * t / 100); },
                                           [](double t) { return 5.0 * (1 + 0.02 * t / 100); });
    CHECK_FALSE(check(drifting, rule).settled);
    // steady, but before half the transient
    CHECK_FALSE(check(hand_record(90, [](double) { return 5.0; }, [](double) { return 5.0; }), rule).settled);
}

TEST_CASE("a run at rest settles as stationary; forth and back settles over whole periods", "[sweeps][early_stop]") {
    const snake::EarlyStopRule rule = rule_of(300, 200);
    const RunRecord rest = hand_record(120, [](double t) { return 1e-4 * std::sin(t); }, [](double) { return 0.0; });
    CHECK(check(rest, rule).reason == "settled: stationary");
    // 0.7 Hz forth and back: a block of 16.7 s holds 11.67 periods, whose share of a period
    // would read as a change of the mean by ~4 % of the amplitude
    auto osc = [](double t) { return 3.0 * std::sin(2 * M_PI * 0.7 * t); };
    const snake::SettleVerdict v = check(hand_record(120, osc, osc), rule);
    CHECK(v.settled);
    CHECK(v.reason == "settled: oscillating");
}

TEST_CASE("an irregular run never settles, however steady its statistics", "[sweeps][early_stop]") {
    const snake::EarlyStopRule rule = rule_of(300, 200);
    // the left-right difference a broadband signal (a logistic map at r = 4 sampled per
    // sample): neither straight nor a regular swing
    std::vector<double> chaos(1, 0.3);
    for (int i = 0; i < 7000; ++i) chaos.push_back(4 * chaos.back() * (1 - chaos.back()));
    auto at = [&chaos](double t) { return chaos[static_cast<std::size_t>(std::llround(t * 50))]; };
    const RunRecord r = hand_record(120, [&](double t) { return 5.0 + at(t); }, [&](double t) { return 5.0 - at(t); });
    const snake::SettleVerdict v = check(r, rule);
    CHECK_FALSE(v.settled);
}
