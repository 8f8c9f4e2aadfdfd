// The exponent from a fitted global model (classify/exponents/global_model.hpp): exact for a map that is
// a polynomial of its delay vector, close for a lattice flow observed in every coordinate
// (where nearest neighbours are too far apart for the divergence method), zero for a limit
// cycle, and refused for linear stochastic processes. Every reference is Benettin's method on
// the same equations, computed here.
#include "classify/model_tests/benettin.hpp"
#include "classify/exponents/global_model.hpp"
#include "classify/model_tests/reference_flows.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace {
using namespace snake::cls;

/// n samples of the system's full state, dt apart, after `skip` time units.
StateSeries observe(snake::TwinSystem& s, double dt, std::size_t n, double skip) {
    return states_of_columns(snake::sample_observable(s, dt, n, {}, skip));
}

double benettin(snake::TwinSystem& s, double transient, double interval, int intervals) {
    return snake::largest_lyapunov(s, transient, interval, intervals).exponent;
}
}  // namespace

TEST_CASE("monomials of degree <= 2 in 2 variables: the constant first", "[classify][model]") {
    const auto m = monomials(2, 2);
    const std::vector<std::vector<std::size_t>> want = {{}, {0}, {1}, {0, 0}, {0, 1}, {1, 1}};
    CHECK(m == want);
    CHECK(monomials(40, 2).size() == 861);
    CHECK(monomials(10, 3).size() == 286);
}

TEST_CASE("the Henon map from its state: an exact quadratic model and the exponent of Benettin's method", "[classify][model]") {
    auto h = snake::henon_twin();
    const StateSeries s = observe(*h, 1, 5000, 100);
    const ModelExponent r = model_exponent(s, 1, false);
    INFO(r.note << ": " << r.exponent << " +- " << r.uncertainty);
    REQUIRE(r.accepted);
    CHECK(r.fit.degree == 2);
    CHECK(r.fit.error < 1e-8);
    CHECK(r.linear_error > 0.1);
    auto ref = snake::henon_twin();
    const double want = benettin(*ref, 100, 1, 20000);
    CHECK(r.exponent == Approx(want).epsilon(0.03));
    CHECK(r.uncertainty < 0.02);
}

TEST_CASE("Lorenz-96 (N = 10) observed in every coordinate: the exponent within 5 % of Benettin's", "[classify][model]") {
    auto l96 = snake::lorenz96_twin(10);
    const StateSeries s = observe(*l96, 0.05, 20000, 50);
    const ModelExponent r = model_exponent(s, 0.05, true);
    INFO(r.note << ": " << r.exponent << " +- " << r.uncertainty);
    REQUIRE(r.accepted);
    CHECK(r.fit.degree == 2);  // the equations are quadratic
    CHECK(r.fit.error < 0.01);
    auto ref = snake::lorenz96_twin(10);
    const double want = benettin(*ref, 20, 0.2, 1500);
    INFO("Benettin " << want);
    CHECK(r.exponent == Approx(want).epsilon(0.05));
}

TEST_CASE("a limit cycle: a cubic model from its approach and an exponent near zero - on the cycle alone no model", "[classify][model]") {
    // Stuart-Landau from r = 0.5: the approach to the cycle shows the cubic term
    auto cycle = snake::limit_cycle_twin();
    const StateSeries s = observe(*cycle, 0.05, 8000, 0);
    const ModelExponent r = model_exponent(s, 0.05, true);
    INFO(r.note << ": " << r.exponent << " +- " << r.uncertainty);
    REQUIRE(r.accepted);
    CHECK(r.fit.degree == 3);
    CHECK(std::fabs(r.exponent) < 0.02);
    // on the cycle itself the motion is a linear rotation: refused as linear
    auto on = snake::limit_cycle_twin();
    const ModelExponent l = model_exponent(observe(*on, 0.05, 8000, 50), 0.05, true);
    INFO(l.note);
    CHECK_FALSE(l.accepted);
    CHECK(l.linear_error < 1e-3);
}

TEST_CASE("linear stochastic processes get no model", "[classify][model]") {
    std::mt19937 g(3);
    std::normal_distribution<double> e(0, 1);
    SECTION("three cross-coupled AR processes, as a map") {
        StateSeries s;
        s.n = 8000;
        s.d = 3;
        double a = 0, b = 0, c = 0;
        for (std::size_t i = 0; i < s.n; ++i) {
            const double common = e(g);
            a = 0.95 * a + common;
            b = 0.9 * b + 0.5 * common + e(g);
            c = 0.8 * c + 0.3 * a + e(g);
            s.values.insert(s.values.end(), {a, b, c});
        }
        const ModelExponent r = model_exponent(s, 1, false);
        INFO(r.note);
        CHECK_FALSE(r.accepted);
        CHECK(r.fit.error > 0.2);
    }
    SECTION("a noisy damped oscillator sampled finely, position and velocity, as a flow") {
        StateSeries s;
        s.n = 8000;
        s.d = 2;
        double x = 0, v = 0;
        const double h = 0.001;
        for (std::size_t i = 0; i < s.n; ++i) {
            for (int k = 0; k < 50; ++k) {
                v += h * (-4 * x - 0.2 * v) + std::sqrt(h) * e(g);
                x += h * v;
            }
            s.values.insert(s.values.end(), {x, v});
        }
        const ModelExponent r = model_exponent(s, 0.05, true);
        INFO(r.note);
        CHECK_FALSE(r.accepted);
    }
}

TEST_CASE("a periodic orbit of a map does not determine a model: refused, not an exponent", "[classify][model]") {
    // the logistic map at r = 3.74 (a period-5 window) in two delays: the orbit's 5 points (10
    // distinct states to the last bit) for a cubic model's 10 terms, fitted exactly by many
    // polynomials whose Jacobians differ (one gave a "resolved" positive exponent and a chaotic
    // label to two columns of the window)
    std::vector<double> x(5000);
    double v = 0.3;
    for (int i = 0; i < 2000; ++i) v = 3.74 * v * (1 - v);
    for (double& s : x) s = v = 3.74 * v * (1 - v);
    const std::vector<double> a(x.begin(), x.end() - 1), b(x.begin() + 1, x.end());
    const StateSeries s = states_of_columns({a, b});
    CHECK(distinct_states(s, s.n) <= 10);
    const ModelExponent r = model_exponent(s, 1, false);
    INFO(r.note);
    CHECK_FALSE(r.accepted);
    CHECK_THAT(r.note, Catch::Contains("distinct states for") && Catch::Contains("do not determine the model"));
    // the chaotic logistic map in the same two delays: every state distinct, the model stands
    std::vector<double> y(5000);
    v = 0.3;
    for (double& s2 : y) s2 = v = 4 * v * (1 - v) * 0.999 + 0.0005;
    const StateSeries c = states_of_columns({std::vector<double>(y.begin(), y.end() - 1), std::vector<double>(y.begin() + 1, y.end())});
    CHECK(distinct_states(c, c.n) == c.n);
}

TEST_CASE("states on a curve: the tangent vector kept on it, where the data determine the Jacobians", "[classify][model]") {
    constexpr double kPi = 3.14159265358979323846;
    // A sine with two phase jumps and its copy 2 samples later: the states lie on an ellipse
    // (but for the rows across a jump), where the monomials of a cubic are dependent. Fitted as
    // a flow, the Jacobians across the ellipse are not determined by the data: they gave a
    // "resolved" exponent of 150 per time unit and a chaotic label to two columns.
    std::vector<double> x(10000);
    double phase = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (i == 3000 || i == 7000) phase += 2.0;
        x[i] = std::sin(2 * kPi * 0.01 * static_cast<double>(i) + phase);
    }
    const StateSeries e = states_of_columns({std::vector<double>(x.begin(), x.end() - 2), std::vector<double>(x.begin() + 2, x.end())});
    const ModelExponent r = model_exponent(e, 0.01, true);
    INFO(r.note << ": " << r.exponent << " +- " << r.uncertainty);
    REQUIRE(r.accepted);
    CHECK(r.relations.weights.size() == 3);  // the ellipse's equation times 1, x and y
    CHECK(r.relations.departures > 0);       // the rows across the jumps
    CHECK(r.relations.departures < e.n / 10);
    CHECK_FALSE(r.exponent - 2 * r.uncertainty > 0);  // the motion along the ellipse: no positive exponent
    CHECK_THAT(r.note, Catch::Contains("polynomial relation") && Catch::Contains("kept on the manifold"));
    // A chaotic logistic map in two delays lies on its own graph x_n+1 = f(x_n): the exponent
    // along the graph is the map's, the mean of ln |f'(x)| over the orbit.
    std::vector<double> y(8000);
    double v = 0.3, want = 0;
    for (double& s2 : y) {
        want += std::log(std::fabs(3.996 * (1 - 2 * v))) / static_cast<double>(y.size());
        s2 = v = 3.996 * v * (1 - v) + 0.0005;
    }
    const StateSeries g = states_of_columns({std::vector<double>(y.begin(), y.end() - 1), std::vector<double>(y.begin() + 1, y.end())});
    const ModelExponent l = model_exponent(g, 1, false);
    INFO(l.note << ": " << l.exponent << " +- " << l.uncertainty);
    REQUIRE(l.accepted);
    CHECK_FALSE(l.relations.weights.empty());
    CHECK(l.relations.departures == 0);
    CHECK(l.exponent == Approx(want).epsilon(0.03));
    // The Henon map's state fills its attractor: no relation among a quadratic's terms.
    auto h = snake::henon_twin();
    const ModelExponent hm = model_exponent(observe(*h, 1, 5000, 100), 1, false);
    REQUIRE(hm.accepted);
    CHECK(hm.relations.weights.empty());
    CHECK(hm.relations.smallest > 1e-4);
}
