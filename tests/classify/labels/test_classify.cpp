// Labels and exponents of reference series, with no parameter given.
#include "classify/labels/classify.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "classify/model_tests/benettin.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

using snake::cls::Label;

using snake::cls::classify_series;

TEST_CASE("logistic map r = 4 is chaotic with exponent ln 2", "[classify]") {
    const auto ev = classify_series(snake::cls::reference::logistic(4.0, 10000), 1.0);
    INFO(ev.reason);
    CHECK(ev.label == Label::chaotic);
    // a map whose delay vector is its state: the quadratic model's Jacobians (exact here)
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::model);
    CHECK(ev.model.fit.degree == 2);
    CHECK(ev.exponent == Approx(std::log(2.0)).epsilon(0.02));
    CHECK(ev.lyapunov.exponent == Approx(std::log(2.0)).epsilon(0.10));  // the divergence estimate agrees
    CHECK(ev.zero_one.K > 0.9);
}

TEST_CASE("logistic map r = 3.5 is periodic", "[classify]") {
    const auto ev = classify_series(snake::cls::reference::logistic(3.5, 10000), 1.0);
    INFO(ev.reason);
    CHECK(ev.label == Label::periodic);
    CHECK(ev.zero_one.K < 0.2);
    CHECK(ev.spectrum.independent == 1);
}

TEST_CASE("Henon map (1.4 and 0.3) is chaotic with exponent 0.419", "[classify]") {
    const auto ev = classify_series(snake::cls::reference::henon(10000), 1.0);
    INFO(ev.reason);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::model);
    CHECK(ev.exponent == Approx(0.419).epsilon(0.02));
    CHECK(ev.lyapunov.exponent == Approx(0.419).epsilon(0.15));
}

TEST_CASE("Lorenz x(t) is chaotic with exponent 0.906 per time unit", "[classify]") {
    const auto ev = classify_series(snake::cls::reference::lorenz(20000, 0.01), 0.01);
    INFO(ev.reason << " lag " << ev.lag << " m " << ev.dimension);
    CHECK(ev.label == Label::chaotic);
    // one coordinate of a flow: no model, the divergence of neighbours
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::divergence);
    CHECK_FALSE(ev.model.accepted);
    CHECK(ev.exponent == ev.lyapunov.exponent);
    CHECK(ev.lyapunov.exponent == Approx(0.906).epsilon(0.15));
    CHECK(ev.lyapunov.uncertainty > 0);
    CHECK(ev.lyapunov.resolved());  // its neighbours are ~130 times closer than unrelated points,
    CHECK(ev.lyapunov.check_exponent == Approx(ev.lyapunov.exponent).epsilon(0.1));  // and two delays more change the slope by 2 %
    CHECK(snake::cls::lyapunov_not_applicable(ev).empty());
    CHECK(ev.lag > 1);  // an oversampled flow gets a lag from its mutual information
    CHECK(ev.dimension >= 3);
}

TEST_CASE("a sine is periodic and two incommensurate sines are quasiperiodic", "[classify]") {
    const double dt = 0.01;
    const auto sine = classify_series(snake::cls::reference::sampled(10000, dt, [](double t) { return std::sin(2 * M_PI * 1.3 * t); }), dt);
    CHECK(sine.label == Label::periodic);
    CHECK(sine.spectrum.dominant == Approx(1.3).epsilon(0.05));
    const auto qp = classify_series(snake::cls::reference::sampled(10000, dt,
                                                 [](double t) {
                                                     return std::sin(2 * M_PI * t) + 0.7 * std::sin(2 * M_PI * std::sqrt(2.0) * t);
                                                 }),
                                    dt);
    INFO(qp.reason);
    CHECK(qp.label == Label::quasiperiodic);
    CHECK(qp.spectrum.independent == 2);
    CHECK(qp.zero_one.K < 0.3);
}

TEST_CASE("white noise and AR(1) noise are noise and not chaos", "[classify]") {
    for (const auto& x : {snake::cls::reference::white(10000), snake::cls::reference::ar1(10000, 0.9)}) {
        const auto ev = classify_series(x, 1.0);
        INFO(ev.reason);
        CHECK(ev.label == Label::noise);
        CHECK(ev.surrogates_run);
    }
}

TEST_CASE("red and 1/f noise and noise through a static nonlinearity are noise and not chaos", "[classify]") {
    // 1/f (reference::pink: equal power per octave from 2 to 256 samples); static nonlinearities of red noise: the classic false positive of surrogate
    // tests that do not adjust the amplitudes.
    std::mt19937 g(5);
    std::normal_distribution<double> n(0, 1);
    std::vector<double> red(10000);
    double r = 0;
    for (double& v : red) v = r = 0.95 * r + n(g);
    std::vector<double> pink = snake::cls::reference::pink(10000);
    std::vector<double> cubed = red, exponential = red;
    for (double& v : cubed) v = v * v * v;
    for (double& v : exponential) v = std::exp(v / 3);
    for (const auto* x : {&red, &pink, &cubed, &exponential}) {
        const auto ev = classify_series(*x, 1.0);
        INFO(ev.reason);
        CHECK(ev.label == Label::noise);
        CHECK(ev.surrogates_run);
    }
}

TEST_CASE("a damped oscillation is a fixedpoint", "[classify]") {
    const double dt = 0.01;
    const auto ev =
        classify_series(snake::cls::reference::sampled(10000, dt, [](double t) { return std::exp(-0.5 * t) * std::sin(2 * M_PI * 2 * t); }), dt);
    CHECK(ev.label == Label::fixedpoint);
}

TEST_CASE("unusable series are refused with a reason", "[classify]") {
    CHECK_THROWS_WITH(classify_series(std::vector<double>(5000, 2.0), 1.0), Catch::Contains("constant"));
    CHECK_THROWS_WITH(classify_series(std::vector<double>(50, 1.0), 1.0), Catch::Contains("too few points"));
    auto x = snake::cls::reference::white(1000);
    x[17] = std::nan("");
    CHECK_THROWS_WITH(classify_series(x, 1.0), Catch::Contains("not finite"));
}

TEST_CASE("the label does not depend on the scale of the data", "[classify]") {
    // Two incommensurate sines and white noise at scales from 1e-200 to 1e300: the same
    // labels, the same 0-1 test K, the same exponent (the classifier normalizes first).
    const double dt = 0.01;
    const auto qp = snake::cls::reference::sampled(8000, dt, [](double t) {
        return std::sin(2 * M_PI * t) + 0.7 * std::sin(2 * M_PI * std::sqrt(2.0) * t);
    });
    const auto noise = snake::cls::reference::white(8000);
    const auto base_qp = classify_series(qp, dt), base_noise = classify_series(noise, 1.0);
    for (double scale : {1e-200, 1e-100, 1e10, 1e100, 1e160, 1e300}) {
        INFO("scale " << scale);
        std::vector<double> a = qp, b = noise;
        for (double& v : a) v *= scale;
        for (double& v : b) v *= scale;
        const auto ea = classify_series(a, dt), eb = classify_series(b, 1.0);
        CHECK(ea.label == base_qp.label);
        CHECK(eb.label == base_noise.label);
        CHECK(ea.zero_one.K == Approx(base_qp.zero_one.K).margin(1e-9));
        CHECK(eb.lyapunov.exponent == Approx(base_noise.lyapunov.exponent).margin(1e-9));
    }
}

TEST_CASE("split evidence gives undetermined instead of a forced label", "[classify]") {
    using snake::cls::broadband_stage;
    using snake::cls::Determinism;
    using snake::cls::ExponentChoice;
    const snake::cls::LyapunovResult divergence;
    const auto label = [&](bool deterministic, double exponent, double uncertainty) {
        return broadband_stage(Determinism{deterministic, "e"}, 0.5, ExponentChoice{exponent, uncertainty, snake::cls::ExponentMethod::model, 1000},
                               divergence)
            .label;
    };
    CHECK(label(true, 0.5, 0.1) == Label::chaotic);
    CHECK(label(true, 0.01, 0.05) == Label::undetermined);  // deterministic, exponent within its error of 0
    CHECK(label(true, -0.2, 0.05) == Label::undetermined);
    CHECK(label(false, 0.5, 0.1) == Label::noise);  // Rosenstein's positive slope on noise
    CHECK(label(false, -0.1, 0.05) == Label::noise);
    snake::cls::Evidence e;
    e.label = Label::undetermined;
    e.rule = snake::cls::Rule::split;
    CHECK_THAT(snake::cls::lyapunov_not_applicable(e), Catch::Contains("not positive beyond its error"));
}

TEST_CASE("Mackey-Glass (tau 17 and 30, sampled every time unit) is chaotic with the exponent of its equations", "[classify]") {
    // A delay equation: slow chaos (one e-fold in about 200 samples). The reference is the
    // largest exponent of the same discretized equations, by Benettin's method on its history.
    for (const double tau : {17.0, 30.0}) {
        auto twin = snake::mackey_glass_twin(tau);
        const double reference = snake::largest_lyapunov(*twin, 1000, 10, 3000).exponent;
        auto run = snake::mackey_glass_twin(tau);
        const std::vector<double> x = snake::sample_observable(*run, 1.0, 20000, {run->dimension() - 1}, 500)[0];  // x(t)
        const auto ev = classify_series(x, 1.0);
        INFO("tau " << tau << ": Benettin " << reference << ", series " << ev.lyapunov.exponent << " +- " << ev.lyapunov.uncertainty
                    << " (m " << ev.dimension << ", curve of " << ev.lyapunov.rosenstein.steps.size() << " samples)");
        CHECK(reference > 0.003);
        CHECK(ev.label == Label::chaotic);
        CHECK(ev.lyapunov.resolved());  // neighbours 40-150 times closer than unrelated points
        CHECK(ev.lyapunov.exponent == Approx(reference).epsilon(0.15));
    }
}

TEST_CASE("coupled logistic maps seen at one site: an alternating map is not taken for a flow, and chaos is not shown", "[classify]") {
    // Diffusive coupling makes successive values anticorrelated (rho_1 = -0.58 at eps = 0.1):
    // the lag must stay 1 (a map), else the guard predicts 12 steps ahead and sees noise.
    auto lattice = snake::coupled_map_lattice_twin(10, 0.1);
    lattice->advance_reference(1000);
    std::vector<double> x;
    for (int i = 0; i < 10000; ++i) {
        lattice->advance_reference(1);
        x.push_back(lattice->observable(false)[0]);
    }
    const auto ev = classify_series(x, 1.0);
    INFO(ev.reason << "; exponent " << ev.lyapunov.exponent);
    CHECK(ev.lag == 1);
    // deterministic and a positive slope, but the exponent is not resolved (below): undetermined
    CHECK(ev.label == Label::undetermined);
    CHECK(ev.rule == snake::cls::Rule::unresolved);
    CHECK_THAT(ev.reason, Catch::Contains("chaos not shown"));
    CHECK(ev.lyapunov.exponent > 0.3);
    // but one site's slope falls with every delay added (0.71 at m = 4, 0.50 at m = 6, the
    // lattice's exponent is 0.45): it is the site's own stretching, not the lattice's
    // exponent, and it is not shown
    CHECK(ev.lyapunov.check_dimension == ev.lyapunov.dimension + 2);
    CHECK(ev.lyapunov.check_exponent < 0.8 * ev.lyapunov.exponent);
    CHECK_FALSE(ev.lyapunov.resolved());
    CHECK_THAT(snake::cls::lyapunov_not_applicable(ev), Catch::Contains("the slope depends on the embedding"));
}
