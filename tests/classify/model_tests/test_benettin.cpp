// The largest Lyapunov exponent from the equations, against known values: Lorenz, Henon,
// a limit cycle, and the isolated wheel (engine/wheel) on its rotating limit cycle.
#include "classify/model_tests/benettin.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "engine/wheel/model.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::BenettinOptions;

TEST_CASE("Lorenz (10 28 8/3): 0.906 within 3 percent and converged", "[classify][benettin]") {
    auto lorenz = snake::lorenz_twin();
    BenettinOptions o;
    o.transient = 50;
    o.interval = 0.5;
    o.intervals = 1000;
    const auto r = snake::largest_lyapunov(*lorenz, o);
    INFO("lambda " << r.exponent << " +- " << r.uncertainty << ", last half " << r.last_half);
    CHECK(r.intervals == 1000);
    CHECK(r.exponent == Approx(0.9056).epsilon(0.03));
    CHECK(r.converged);
    CHECK(r.uncertainty > 0);
    CHECK(r.uncertainty < 0.05);
    CHECK(r.running.size() == 1000);
    CHECK(r.running.back() == r.exponent);
}

TEST_CASE("Henon (1.4 0.3): 0.419 per iteration within 3 percent", "[classify][benettin]") {
    auto henon = snake::henon_twin();
    BenettinOptions o;
    o.transient = 100;
    o.interval = 1;
    o.intervals = 20000;
    const auto r = snake::largest_lyapunov(*henon, o);
    INFO("lambda " << r.exponent << " +- " << r.uncertainty);
    CHECK(r.exponent == Approx(0.4192).epsilon(0.03));
    CHECK(r.converged);
}

TEST_CASE("a limit cycle: exponent within 0.02 of zero", "[classify][benettin]") {
    auto cycle = snake::limit_cycle_twin();
    BenettinOptions o;
    o.transient = 20;
    o.interval = 0.5;
    o.intervals = 400;
    const auto r = snake::largest_lyapunov(*cycle, o);
    INFO("lambda " << r.exponent << " +- " << r.uncertainty);
    CHECK(std::fabs(r.exponent) < 0.02);
}

TEST_CASE("the isolated wheel on its rotating limit cycle: exponent within 0.02 of zero or below",
          "[classify][benettin]") {
    snake::wheel::Params p;  // tau 0.2, I 0.25, f 0.5
    p.a = 1.5;
    p.k = 6.0;               // above HE = 4.68: a stable rotating cycle (docs/wheel_theory.md)
    auto field = [p](const std::vector<double>& s, std::vector<double>& ds) {
        const snake::wheel::State d = snake::wheel::field(p, snake::wheel::State(s[0], s[1], s[2]));
        for (int i = 0; i < 3; ++i) ds[static_cast<std::size_t>(i)] = d[i];
    };
    snake::OdeTwin wheel(field, {0.0, 1.5, 8.0}, 0.002, "isolated wheel (x, phi, omega)");
    BenettinOptions o;
    o.transient = 50;
    o.interval = 0.5;
    o.intervals = 1000;
    const double phi0 = wheel.observable(false)[1];
    const auto r = snake::largest_lyapunov(wheel, o);
    const double turns = (wheel.observable(false)[1] - phi0) / (2 * M_PI);
    INFO("lambda " << r.exponent << " +- " << r.uncertainty << ", turns " << turns);
    CHECK(turns > 200);  // it rotates: the cycle, not a resting state
    CHECK(r.exponent < 0.02);
    CHECK(r.exponent > -0.02);  // a neutral phase along the cycle: not strictly negative
}

TEST_CASE("a failing system stops the estimate with a note", "[classify][benettin]") {
    auto blowup = [](const std::vector<double>& s, std::vector<double>& ds) { ds[0] = s[0] * s[0]; };
    snake::OdeTwin sys(blowup, {1.0}, 0.01, "dx/dt = x^2");
    BenettinOptions o;
    o.interval = 0.5;
    o.intervals = 10;
    const auto r = snake::largest_lyapunov(sys, o);
    CHECK_FALSE(r.healthy);
    CHECK(r.intervals < 10);
    CHECK(r.note.find("failed") != std::string::npos);
}

TEST_CASE("uncoupled logistic maps: ln 2 per iteration, and coupling keeps the lattice chaotic", "[classify][benettin]") {
    BenettinOptions o;
    o.transient = 100;
    o.interval = 1;
    o.intervals = 20000;
    auto free = snake::coupled_map_lattice_twin(10, 0.0);
    const auto r0 = snake::largest_lyapunov(*free, o);
    INFO("eps 0: " << r0.exponent << " +- " << r0.uncertainty);
    CHECK(r0.exponent == Approx(std::log(2.0)).epsilon(0.02));
    auto coupled = snake::coupled_map_lattice_twin(10, 0.3);
    const auto r1 = snake::largest_lyapunov(*coupled, o);
    INFO("eps 0.3: " << r1.exponent << " +- " << r1.uncertainty);
    CHECK(r1.exponent > 0.2);
    CHECK(r1.converged);
}

TEST_CASE("Lorenz-96 (F = 8): a positive exponent that does not depend on how it is measured", "[classify][benettin]") {
    // the reference of high-dimensional chaos for the classifier's tests: computed here from
    // the equations, with two renormalization intervals and two start directions
    for (int n : {10, 40}) {
        double value[2];
        for (int v = 0; v < 2; ++v) {
            auto l96 = snake::lorenz96_twin(n);
            BenettinOptions o;
            o.transient = 20;
            o.interval = v == 0 ? 0.2 : 0.5;
            o.intervals = static_cast<int>(300 / o.interval);
            o.seed = 1 + static_cast<unsigned long long>(v);
            const auto r = snake::largest_lyapunov(*l96, o);
            INFO("N " << n << " interval " << o.interval << ": " << r.exponent << " +- " << r.uncertainty);
            CHECK(r.exponent > 0.5);
            CHECK(r.converged);
            value[v] = r.exponent;
        }
        INFO("N " << n << ": " << value[0] << " and " << value[1]);
        CHECK(value[0] == Approx(value[1]).epsilon(0.1));
    }
}
