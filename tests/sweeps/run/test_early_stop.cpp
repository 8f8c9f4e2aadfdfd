// The early stop's rule (sweeps/run/early_stop.hpp) on records made by hand, where the truth
// is known, and on simulated runs against the same runs at full length.
#include "sweeps/run/early_stop.hpp"

#include "engine/simulation.hpp"
#include "sweeps/file/label_sweep.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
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
    return snake::settle_check(r, rule);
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

TEST_CASE("the rule's blocks: a sixth of the statistics window (at least 10 s and 256 samples) from half the transient on and none when off or too short",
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

TEST_CASE("a steady straight run settles but the same run drifting by 2 % per 100 s does not",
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

TEST_CASE("a run at rest settles as stationary and forth and back settles despite a block's share of a period", "[sweeps][early_stop]") {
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

TEST_CASE("no early stop in an arena with objects and on a slope the direction is compared", "[sweeps][early_stop]") {
    snake::SimSpec s;
    s.numerics.duration = 300;
    s.numerics.transient = 200;
    s.numerics.early_stop = true;
    CHECK(snake::early_stop_rule(s).block > 0);
    CHECK(snake::early_stop_rule(s).heading_free);
    s.arena.slope = 0.02;
    CHECK_FALSE(snake::early_stop_rule(s).heading_free);
    s.arena.slope = 0;
    s.arena.walls.push_back(snake::WallSpec{});
    CHECK(snake::early_stop_rule(s).block == 0);
    s.arena.walls.clear();
    s.arena.boxes.push_back(snake::BoxSpec{});
    CHECK(snake::early_stop_rule(s).block == 0);
}

namespace {
std::vector<double> as_stored(const std::vector<double>& v) {
    std::vector<double> r;
    for (double x : v) r.push_back(static_cast<double>(static_cast<float>(x)));
    return r;
}
snake::cls::RobotEvidence label_of(const RunRecord& r) {
    return snake::robot_evidence(r.t, as_stored(r.omega), static_cast<std::size_t>(r.wheels), as_stored(r.joint_yaw),
                                 static_cast<std::size_t>(r.joints), r.stats.from, {});
}
}  // namespace

TEST_CASE("a meandering train stopped early has the label and statistics of its full-length run and the same samples up to the stop",
          "[sweeps][early_stop][physics]") {
    snake::SimSpec s;
    s.cars = 3;
    s.car.k = 1;
    s.controller.a = 1.5;
    s.numerics.duration = 300;
    s.numerics.transient = 200;
    s.numerics.record_rate = 50;
    const RunRecord full = snake::Simulation(s).run();
    s.numerics.early_stop = true;
    const RunRecord early = snake::Simulation(s).run(snake::early_stop_control(s));
    CHECK(full.stop_reason == "duration");
    CHECK(full.stopped_at == Approx(300));
    REQUIRE(early.stop_reason == "settled: meandering");
    CHECK(early.stopped_at < 150);
    CHECK(early.stats.from == Approx(early.stopped_at - 4 * snake::early_stop_rule(s).block).margin(0.03));
    CHECK(early.stats.window == Approx(4 * snake::early_stop_rule(s).block).margin(0.03));
    // the same physics up to the stop, bit for bit
    REQUIRE(early.t.size() < full.t.size());
    CHECK(std::equal(early.omega.begin(), early.omega.end(), full.omega.begin()));
    CHECK(std::equal(early.com.begin(), early.com.end(), full.com.begin()));
    CHECK(label_of(early).label == label_of(full).label);
    CHECK(label_of(full).label == snake::cls::RobotLabel::meandering);
    for (auto [a, b] : {std::pair{early.stats.mean_omega, full.stats.mean_omega},
                        {early.stats.mean_abs_omega, full.stats.mean_abs_omega},
                        {early.stats.mean_speed, full.stats.mean_speed}})
        CHECK(a == Approx(b).epsilon(0.01));
    // early_stop off: run(control) is run(), bit for bit
    s.numerics.early_stop = false;
    snake::SimSpec shorter = s;
    shorter.numerics.duration = 20;
    shorter.numerics.transient = 10;
    CHECK(snake::Simulation(shorter).run(snake::early_stop_control(shorter)).hash() == snake::Simulation(shorter).run().hash());
}
