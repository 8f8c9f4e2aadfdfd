// Model tests of one robot run (sweeps/studies/model_chaos.hpp): what they compute, store and report.
// The physics claims (a regular mode is regular, the irregular mode chaotic) are the slow
// tests at the end.
#include "sweeps/studies/model_chaos.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::ModelChaosOptions;
using snake::SimSpec;

namespace {
SimSpec spec_for(double k, double a, double duration, double transient) {
    SimSpec s;
    s.cars = 5;
    s.car.k = k;
    s.controller.a = a;
    s.numerics.duration = duration;
    s.numerics.transient = transient;
    return s;
}
}  // namespace

TEST_CASE("model tests of a short run: intervals and cost add up and the results are stored", "[sweeps][model]") {
    ModelChaosOptions o;
    o.pairs = 3;
    o.deltas = {1e-8, 1e-6};
    o.max_horizon = 2;
    o.min_horizon = 2;
    o.spacing = 1;
    o.settle = 1;
    const auto r = snake::model_chaos_tests(spec_for(2.0, 1.0, 6.0, 2.0), o);
    CHECK(r.lyapunov.intervals == 8);  // (6 - 2) s / 0.5 s
    CHECK(r.lyapunov.running.size() == 8);
    CHECK(std::isfinite(r.lyapunov.exponent));
    REQUIRE(r.cross_run);
    CHECK(r.cross.pairs == 3);
    CHECK(r.cross.horizon == 2);
    CHECK(r.exponent_verdict != snake::ModelVerdict::undetermined);
    // transient 2 s, settle and span twice (reference and twin), cross-distance
    CHECK(r.simulated == Approx(2 + 2 * (1 + 4) + r.cross.simulated));
    snake::out::RunData run;
    snake::add_model_chaos(r, run);
    CHECK(std::get<double>(run.attrs.at("model_lyapunov")) == r.lyapunov.exponent);
    CHECK(std::get<std::string>(run.attrs.at("model_cross_label")) == r.cross.label);
    REQUIRE(run.arrays.size() == 2);
    CHECK(run.arrays[0].name == "model_lyapunov_running");
    CHECK(run.arrays[1].rows == 2);
    const std::string json = snake::to_json(r);
    CHECK(json.find("\"exponent\": ") != std::string::npos);
    CHECK(json.find("\"nu\": ") != std::string::npos);
    CHECK(snake::to_text(r).find("model_lyapunov") == 0);
}

// The robot's modes from the model (docs/classify.md, "Chaos from the model"): 5 cars, flat,
// a = 1, 100 s with the first 40 s left out; about a minute each.
TEST_CASE("5 cars running straight (k = 1): exponent within its uncertainty of zero and regular", "[sweeps][model][slow]") {
    const auto r = snake::model_chaos_tests(spec_for(1.0, 1.0, 100, 40));
    INFO("lambda " << r.lyapunov.exponent << " +- " << r.lyapunov.uncertainty << ", nu " << r.cross.nu << ", C "
                   << r.cross.correlation);
    CHECK(r.lyapunov.exponent < 2.5 * r.lyapunov.uncertainty + 0.01);
    CHECK(r.exponent_verdict == snake::ModelVerdict::regular);
    CHECK(r.cross.label == "regular");
    CHECK(r.cross.nu == Approx(1.0).margin(0.1));
}

TEST_CASE("5 cars in the irregular mode (a = 1 and k = 5): a positive exponent and strong chaos", "[sweeps][model][slow]") {
    const auto r = snake::model_chaos_tests(spec_for(5.0, 1.0, 100, 40));
    INFO("lambda " << r.lyapunov.exponent << " +- " << r.lyapunov.uncertainty << ", nu " << r.cross.nu << ", C "
                   << r.cross.correlation);
    CHECK(r.lyapunov.exponent > 0.5);
    CHECK(r.lyapunov.exponent > 5 * r.lyapunov.uncertainty);
    CHECK(r.lyapunov.converged);
    CHECK(r.exponent_verdict == snake::ModelVerdict::chaotic);
    CHECK(r.cross.nu < 0.3);
    CHECK(r.cross.label != "regular");
}
