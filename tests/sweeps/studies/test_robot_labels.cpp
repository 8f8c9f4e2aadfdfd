// Locomotion labels from the omega of all wheels: robot-like signals.
#include "sweeps/studies/robot_labels.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <tuple>

#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

using snake::cls::classify_robot;

namespace {
// T x W omega of a 5-car train: every wheel at w0 with a small common modulation at f_mod
// (the controller is not rotationally invariant), plus a slow lateral swing of amplitude
// `swing` at f_swing: left and right wheels in anti-phase, growing towards the tail.
std::vector<double> train(double w0, double f_mod, double swing, double f_swing, double dt, std::size_t T,
                          double noise_amp = 0.0) {
    const std::size_t W = 10;
    std::vector<double> om(T * W);
    std::mt19937 g(3);
    std::normal_distribution<double> nd;
    for (std::size_t t = 0; t < T; ++t) {
        const double time = dt * t;
        for (std::size_t w = 0; w < W; ++w) {
            const double car = static_cast<double>(w / 2);
            const double side = w % 2 ? -1.0 : 1.0;
            om[t * W + w] = w0 + 0.02 * w0 * std::sin(2 * M_PI * f_mod * time) +
                            side * swing * (1 + 0.3 * car) * std::sin(2 * M_PI * f_swing * time - 0.4 * car) +
                            noise_amp * nd(g);
        }
    }
    return om;
}
}  // namespace

TEST_CASE("synchronized wheels with a small modulation are straight", "[classify][robot]") {
    const auto r = classify_robot(train(40, 13.0, 0.0, 0.5, 0.01, 6000), 10, 0.01);
    INFO(r.reason);
    CHECK(r.label == snake::cls::RobotLabel::straight);
    CHECK(r.sync < 0.01);
    CHECK(r.dominant_freq == Approx(13.0).epsilon(0.05));
}

TEST_CASE("an added slow anti-phase swing is meandering", "[classify][robot]") {
    const auto r = classify_robot(train(40, 13.0, 8.0, 0.8, 0.01, 6000), 10, 0.01);
    INFO(r.reason);
    CHECK(r.label == snake::cls::RobotLabel::meandering);
    CHECK(r.swing_freq == Approx(0.8).epsilon(0.1));
    CHECK(std::fabs(std::fabs(r.swing_phase) - M_PI) < 0.3);  // left and right in anti-phase
}

TEST_CASE("at rest is stationary and forth-and-back is oscillating", "[classify][robot]") {
    CHECK(classify_robot(std::vector<double>(6000 * 10, 0.01), 10, 0.01).label == snake::cls::RobotLabel::stationary);
    std::vector<double> om(6000 * 10);
    for (std::size_t t = 0; t < 6000; ++t)
        for (std::size_t w = 0; w < 10; ++w) om[t * 10 + w] = 3.0 * std::sin(2 * M_PI * 0.7 * 0.01 * t);
    CHECK(classify_robot(om, 10, 0.01).label == snake::cls::RobotLabel::oscillating);
}

TEST_CASE("a broadband lateral swing without a resolved exponent is irregular, not chaotic", "[classify][robot]") {
    // the swing's phase wanders randomly: no line in the left-right difference, and no chaos
    // (noise): the residual class, irregular
    const std::size_t T = 6000, W = 10;
    std::vector<double> om(T * W);
    std::mt19937 g(5);
    std::normal_distribution<double> nd;
    double phase = 0;
    for (std::size_t t = 0; t < T; ++t) {
        phase += 2 * M_PI * 0.8 * 0.01 + 0.3 * nd(g);
        for (std::size_t w = 0; w < W; ++w)
            om[t * W + w] = 40 + (w % 2 ? -1.0 : 1.0) * 10 * std::sin(phase + 0.3 * nd(g));
    }
    const auto r = classify_robot(om, W, 0.01);
    INFO(r.reason);
    CHECK(r.label == snake::cls::RobotLabel::irregular);
    CHECK(std::isnan(r.lyapunov));
    CHECK_THAT(r.reason, Catch::Contains("chaos not shown by the data") && Catch::Contains("the model tests decide"));
    // the motion stages alone (what a sweep's worker asks) give the same class, without an exponent
    const auto m = snake::cls::classify_robot_motion(om, W, 0.01);
    CHECK(m.label == snake::cls::RobotLabel::irregular);
    CHECK(snake::cls::residual(m.label));
    CHECK_FALSE(snake::cls::residual(snake::cls::RobotLabel::meandering));
}

namespace {
// T x W omega whose left and right wheels swing with a randomly wandering phase (not straight,
// no line in their difference)
std::vector<double> wandering(std::size_t T, double dt) {
    const std::size_t W = 10;
    std::vector<double> om(T * W);
    std::mt19937 g(5);
    std::normal_distribution<double> nd;
    double phase = 0;
    for (std::size_t t = 0; t < T; ++t) {
        phase += 2 * M_PI * 0.8 * dt + 0.3 * nd(g);
        for (std::size_t w = 0; w < W; ++w) om[t * W + w] = 40 + (w % 2 ? -1.0 : 1.0) * 10 * std::sin(phase + 0.3 * nd(g));
    }
    return om;
}
}  // namespace

TEST_CASE("a residual run is chaotic where the swing's exponent is resolved, else irregular with the reason", "[classify][robot]") {
    // a swing that is a low-dimensional flow: Lorenz x, whose slope the divergence resolves
    const std::vector<double> lorenz = snake::cls::reference::lorenz(20000, 0.01);
    const auto r = classify_robot(wandering(20000, 0.01), 10, 0.01, {}, &lorenz);
    INFO(r.reason);
    REQUIRE(r.label == snake::cls::RobotLabel::chaotic);
    CHECK(r.lyapunov == Approx(0.906).epsilon(0.15));
    // one site of a coupled-map lattice: the slope falls as delays are added, no exponent
    auto lattice = snake::coupled_map_lattice_twin(10, 0.1);
    const std::vector<double> site = snake::sample_observable(*lattice, 1, 8000, {0}, 1000)[0];
    const auto u = classify_robot(wandering(8000, 1), 10, 1, {}, &site);
    INFO(u.reason);
    REQUIRE(u.label == snake::cls::RobotLabel::irregular);
    CHECK(std::isnan(u.lyapunov));
    CHECK_THAT(u.reason, Catch::Contains("not resolved: the slope depends on the embedding"));
}

TEST_CASE("a swing of random phase is not chaotic even where its divergence has a steady slope", "[classify][robot]") {
    // a sine whose phase walks at random (noise, not chaos): its divergence alone had a slope
    // of 17.5 1/s that passed every check of the divergence (the dimension drift, the plateau),
    // and the run was chaotic; as a series it is not
    for (const auto& [seed, walk, jitter] : {std::tuple<unsigned, double, double>{6, 0.2, 0.0}, {6, 0.3, 0.3}}) {
        const std::size_t T = 6000, W = 10;
        std::vector<double> om(T * W), swing(T);
        std::mt19937 g(seed);
        std::normal_distribution<double> nd;
        double phase = 0;
        for (std::size_t t = 0; t < T; ++t) {
            phase += 2 * M_PI * 0.8 * 0.01 + walk * nd(g);
            swing[t] = jitter > 0 ? std::sin(phase + jitter * nd(g)) : std::sin(phase);
            for (std::size_t w = 0; w < W; ++w) om[t * W + w] = 40 + (w % 2 ? -1.0 : 1.0) * 10 * swing[t];
        }
        const auto r = classify_robot(om, W, 0.01, {}, &swing);
        INFO("seed " << seed << ", walk " << walk << ": " << r.reason);
        CHECK(r.label == snake::cls::RobotLabel::irregular);
        CHECK(std::isnan(r.lyapunov));
        CHECK_THAT(r.reason, Catch::Contains("the swing as a series is"));
    }
}
