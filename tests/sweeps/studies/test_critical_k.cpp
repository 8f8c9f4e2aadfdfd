// k_c(start) and k_c(cycle): brackets that the runs at their ends confirm, the same result on
// any number of threads, and the slow-labelled regression of k_c for 5 cars on flat ground.
#include "sweeps/studies/critical_k.hpp"

#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "engine/wheel/cycles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace snake;

namespace {

SimSpec one_car() {
    SimSpec s;
    find_parameter("cars")->set(s, 1);
    find_parameter("a")->set(s, 1);
    return s;
}

KcOptions quick() {
    KcOptions o;
    o.k_lo = 0;
    o.k_hi = 1;
    o.tol = 0.02;
    o.cycle_step = 0.05;
    o.criterion.trial = 20;
    o.criterion.settle = 16;
    o.criterion.window = 8;
    return o;
}

OmegaWindows from_rest(const SimSpec& base, double k, const KcCriterion& c) {
    SimSpec s = base;
    find_parameter("k")->set(s, k);
    Simulation sim(s);
    return mean_abs_omega_ahead(sim, c.trial, c.window);
}

}  // namespace

TEST_CASE("moving from rest: above the threshold now and at its trend a horizon later and in a continuation held", "[kc]") {
    const KcCriterion c;  // 2 rad/s, 20 s windows, 60 s horizon: three windows ahead, hold 0.9
    // settling from a fast start onto a slower cycle (5 cars, a = 0.75, k = 2: 35.0 -> 31.2)
    const OmegaWindows settling{35.0, 31.2};
    CHECK(settling.extrapolated(60, 20) == Approx(31.2 * std::pow(31.2 / 35.0, 3)));
    CHECK(settling.started(c));
    CHECK_FALSE(settling.holds(c));                   // 0.89 of the window before
    CHECK(OmegaWindows{20.0, 31.2}.extrapolated(60, 20) == 31.2);  // rising: taken as flat
    CHECK(OmegaWindows{20.0, 31.2}.started(c));
    CHECK(OmegaWindows{20.0, 31.2}.holds(c));
    CHECK_FALSE(OmegaWindows{30.0, 6.0}.started(c));  // coasting to rest (a fifth per window)
    CHECK_FALSE(OmegaWindows{3.0, 1.9}.started(c));   // below the threshold already
    CHECK_FALSE(OmegaWindows{3.0, 1.9}.holds(c));
    CHECK(OmegaWindows{2.25, 2.2}.started(c));        // 2.2 (2.2 / 2.25)^3 = 2.06
    CHECK_FALSE(OmegaWindows{2.4, 2.2}.started(c));   // 1.69
    CHECK(OmegaWindows{12.0, 11.0}.holds(c));         // a slow decay holds over one window
    const double nan = std::nan("");
    CHECK_FALSE(OmegaWindows{nan, nan}.started(c));   // diverged
    CHECK_FALSE(OmegaWindows{nan, nan}.holds(c));
    KcCriterion no_horizon = c;
    no_horizon.horizon = 0;
    CHECK(OmegaWindows{30.0, 6.0}.started(no_horizon));  // only the level counts
}

TEST_CASE("k_c(start) of one car is bracketed to the tolerance and confirmed by runs from rest at both ends", "[kc]") {
    const KcOptions o = quick();
    std::vector<KcProgress> told;
    const auto r = find_kc({one_car()}, o, [&](const KcProgress& p) { told.push_back(p); });
    REQUIRE(r.size() == 1);
    const KcBracket& s = r[0].start;
    INFO(s.note);
    REQUIRE(s.found());
    CHECK(s.below < s.above);
    CHECK(s.above - s.below <= o.tol + 1e-12);
    // Pinned (snakesweep kc --cars 1 --a 1 --k-hi 1 --tol 0.02 --trial 20 --settle 16 --window 8
    // --step 0.05 gave start (0.34375, 0.359375], cycle (0.121875, 0.134375]): a change of the
    // engine that moves k_c by more than the tolerance fails here.
    CHECK(s.value() == Approx(0.3516).margin(0.02));
    CHECK(from_rest(one_car(), s.above, o.criterion).started(o.criterion));
    CHECK_FALSE(from_rest(one_car(), s.below, o.criterion).started(o.criterion));
    // The moving train keeps its limit cycle below where it can start: hysteresis.
    const KcBracket& c = r[0].cycle;
    INFO(c.note);
    REQUIRE(c.found());
    CHECK(c.above - c.below <= o.tol + 1e-12);
    CHECK(c.above <= s.above);
    CHECK(c.value() == Approx(0.1281).margin(0.03));
    CHECK(c.trials > 0);
    CHECK(c.simulated > o.criterion.trial);
    // The progress: bisection rounds from rest, the continuation's steps, then the cycle's
    // rounds, each bracket narrowing; the last report's totals are the results' own.
    REQUIRE(told.size() >= 3);
    CHECK(told.front().phase == KcProgress::Phase::start);
    CHECK(told.front().round == 1);
    CHECK(told.front().widest == Approx(0.25));  // (0, 1] quartered
    CHECK(told.back().phase == KcProgress::Phase::cycle);
    CHECK(told.back().searching == 0);
    CHECK(told.back().trials == s.trials + c.trials);
    CHECK(told.back().simulated == Approx(s.simulated + c.simulated));
    int steps = 0;
    for (std::size_t i = 1; i < told.size(); ++i) {
        CHECK(told[i].trials > told[i - 1].trials);
        CHECK(static_cast<int>(told[i].phase) >= static_cast<int>(told[i - 1].phase));
        if (told[i].phase == KcProgress::Phase::continuation) CHECK(told[i].k == Approx(s.above - o.cycle_step * ++steps));
    }
    CHECK(steps > 0);
    CHECK_THAT(to_text(told.front(), o), Catch::Equals("k_c(start), round 1: 1 of 1 case narrowing, widest bracket 0.25 N (tol "
                                                       "0.02 N); 5 trials, 100 s simulated"));
}

TEST_CASE("k_c does not depend on the number of threads and runs several cases at once", "[kc]") {
    KcOptions o = quick();
    o.cycle = false;
    SimSpec two = one_car();
    find_parameter("cars")->set(two, 2);
    o.threads = 1;
    const auto a = find_kc({one_car(), two}, o);
    o.threads = 2;
    const auto b = find_kc({one_car(), two}, o);
    REQUIRE(a.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        INFO("case " << i);
        CHECK(a[i].start.below == b[i].start.below);
        CHECK(a[i].start.above == b[i].start.above);
        CHECK(a[i].start.trials == b[i].start.trials);
        CHECK_FALSE(a[i].cycle.found());
    }
}

TEST_CASE("k_c refuses bad options and per-car k or a and says when the interval holds no k_c", "[kc]") {
    KcOptions o = quick();
    o.k_lo = 1;
    o.k_hi = 0.5;
    CHECK_THROWS_AS(find_kc({one_car()}, o), InvalidSpec);
    o = quick();
    o.criterion.window = 12;  // more than half the 20 s trial
    CHECK_THROWS_WITH(find_kc({one_car()}, o), Catch::Contains("window"));
    SimSpec per_car = one_car();
    per_car.per_car.push_back({"k", {1.0}});
    CHECK_THROWS_WITH(find_kc({per_car}, quick()), Catch::Contains("car_k"));
    o = quick();
    o.k_hi = 0.1;  // below k_c(start)
    o.cycle = false;
    const auto r = find_kc({one_car()}, o);
    CHECK_FALSE(r[0].start.found());
    CHECK_THAT(r[0].start.note, Catch::Contains("not moving up to k_hi"));
    CHECK(std::isnan(r[0].start.below));
}

TEST_CASE("k_c refuses tolerances, steps and times that a double and the time limit cannot serve", "[kc]") {
    // each of these ran for hours (tol 1e-300: a bisection without end) or silently did
    // nothing (trial 1e300: 'not moving' at once)
    const auto refuses = [](KcOptions o, const char* field) {
        INFO(field);
        CHECK_THROWS_WITH(find_kc({one_car()}, o), Catch::Contains(field));
        bool named = false;
        for (const auto& e : o.validate()) named |= e.field == field;
        CHECK(named);
    };
    KcOptions o = quick();
    o.tol = 1e-300;
    refuses(o, "tol");
    o = quick();
    o.tol = (o.k_hi - o.k_lo) / std::ldexp(1.0, snake::kMaxBisections) * 1.01;  // just inside
    CHECK(o.validate().empty());
    o = quick();
    o.cycle_step = 1e-300;
    refuses(o, "cycle_step");
    for (double KcCriterion::*t : {&KcCriterion::trial, &KcCriterion::settle, &KcCriterion::horizon}) {
        o = quick();
        o.criterion.*t = 1e300;
        refuses(o, t == &KcCriterion::trial ? "trial" : t == &KcCriterion::settle ? "settle" : "horizon");
    }
}

TEST_CASE("k_c of 5 cars on flat ground with a = 1 stays where snakesweep measured it", "[kc][slow]") {
    // snakesweep kc --cars 5 --a 1 --json (the default criterion: 120 s trials from rest, a
    // continuation in steps of 0.02 N of 60 s each, 20 s windows, 60 s horizon from rest, hold 0.9 in the continuation, tol 0.005) gave
    // at the 2 ms default step start (0.33984375, 0.341796875] and cycle (0.105546875,
    // 0.106796875] (1 min on 2 cores; at the 1 ms step before: start 0.3369, cycle 0.1054;
    // before the friction rows saw the step's torques: start 0.3896, cycle 0.1031).
    SimSpec five;
    find_parameter("cars")->set(five, 5);
    find_parameter("a")->set(five, 1);
    const auto r = find_kc({five}, KcOptions{});
    INFO(r[0].start.note << " / " << r[0].cycle.note);
    REQUIRE(r[0].start.found());
    REQUIRE(r[0].cycle.found());
    CHECK(r[0].start.value() == Approx(0.3408).margin(0.01));
    CHECK(r[0].cycle.value() == Approx(0.1062).margin(0.01));
}

TEST_CASE("the one-car k_c(cycle) is the isolated wheel's fold of rotating cycles at the robot's inertia and friction",
          "[kc][slow]") {
    // docs/wheel_theory.md, "The wheel model and the robot": time in units of tau / 0.2, the
    // torque on the wheel's own inertia plus its half of the car rolled at R, scaled to the
    // model's I = 0.25. Every number from the parameter table (the reference car).
    const SimSpec car = one_car();
    const auto value = [&](const char* name) { return used_value(*find_parameter(name), car); };
    const double R = value("wheel_radius"), m_w = value("wheel_mass"), m_b = value("body_mass");
    const double T = value("tau") / 0.2;                                  // s per model time unit
    const double I_eff = 0.5 * m_w * R * R + 0.5 * (m_b + 2 * m_w) * R * R;  // kg m^2
    const double k_per_N = 0.25 * R * T * T / I_eff;
    wheel::Params p;
    p.a = value("a");
    p.tau = 0.2;
    p.I = 0.25;
    p.f = 0.25 * R * value("wheel_friction") * T / I_eff;
    CHECK(k_per_N == Approx(0.601).epsilon(1e-3));
    CHECK(p.f == Approx(0.0048).epsilon(1e-2));
    p.k = 1;
    const wheel::Cycle c = wheel::settle_rotating(p, 10);
    REQUIRE(c.converged);
    REQUIRE(c.stable);
    wheel::ContinuationOptions opt;
    opt.k_min = 0.01;
    opt.k_max = 2;
    const wheel::Branch b = wheel::continue_cycle(p, c, -1, opt);
    REQUIRE(b.folds.size() == 1);
    const double predicted = b.folds[0] / k_per_N;  // N
    // the robot (snakesweep kc --cars 1 --a 1 --tol 0.01 --k-hi 1: (0.10156, 0.10656] N)
    KcOptions o;
    o.k_hi = 1;
    o.tol = 0.01;
    const auto r = find_kc({car}, o);
    REQUIRE(r[0].cycle.found());
    INFO("the wheel model predicts " << predicted << " N, the robot's k_c(cycle) " << r[0].cycle.value() << " N");
    CHECK(predicted == Approx(0.101).epsilon(0.02));
    CHECK(predicted == Approx(r[0].cycle.value()).epsilon(0.1));
}
