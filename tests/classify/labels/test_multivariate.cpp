// Several observables at once (classify/labels/multivariate.hpp): the mixed embedding's layout, the
// multivariate surrogates' invariants, and the labels of high-dimensional chaos observed in
// several coordinates against linear noise observed in as many.
#include "classify/model_tests/benettin.hpp"
#include "classify/labels/multivariate.hpp"
#include "classify/model_tests/reference_flows.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace {
using namespace snake::cls;

Columns observe(snake::TwinSystem& s, double dt, std::size_t n, const std::vector<int>& coords, double skip) {
    return snake::sample_observable(s, dt, n, coords, skip);
}

double benettin(snake::TwinSystem& s, double transient, double interval, int intervals) {
    return snake::largest_lyapunov(s, transient, interval, intervals).exponent;
}

std::vector<int> all_coordinates(int n) {
    std::vector<int> c;
    for (int i = 0; i < n; ++i) c.push_back(i);
    return c;
}

/// Three cross-coupled linear AR processes (red noise with cross-correlations).
Columns linear_noise(std::size_t n, unsigned seed) {
    std::mt19937 g(seed);
    std::normal_distribution<double> e(0, 1);
    Columns x(3, std::vector<double>(n));
    double a = 0, b = 0, c = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double common = e(g);
        a = 0.95 * a + common;
        b = 0.9 * b + 0.5 * common + e(g);
        c = 0.8 * c + 0.3 * a + e(g);
        x[0][i] = a;
        x[1][i] = b;
        x[2][i] = c;
    }
    return x;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const double n = static_cast<double>(a.size());
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / std::sqrt(saa * sbb);
}
}  // namespace

TEST_CASE("a mixed embedding ends every delay vector at a common time", "[classify][multivariate]") {
    const Columns x = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {10, 11, 12, 13, 14, 15, 16, 17, 18, 19}};
    const MixedEmbedding m = mixed_embedding(x, {2, 1}, {3, 2});  // x0(t), x0(t-2), x0(t-4); x1(t), x1(t-1)
    CHECK(m.span == 4);
    CHECK(m.e.m == 5);
    REQUIRE(m.e.n == 6);
    CHECK(std::vector<double>(m.e.points.begin(), m.e.points.begin() + 5) == std::vector<double>{4, 2, 0, 14, 13});
    CHECK(std::vector<double>(m.e.points.end() - 5, m.e.points.end()) == std::vector<double>{9, 7, 5, 19, 18});
}

TEST_CASE("multivariate surrogates keep each column's values and spectrum and the cross-correlation", "[classify][multivariate]") {
    const Columns x = linear_noise(4096, 3);
    const Columns s = multivariate_iaaft(x, 11);
    REQUIRE(s.size() == 3);
    for (std::size_t c = 0; c < 3; ++c) {
        auto a = x[c], b = s[c];
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        CHECK(a == b);            // the same values
        CHECK(s[c] != x[c]);      // in another order
    }
    // the cross-correlation at lag 0 survives (independent shuffles would destroy it)
    const double r01 = correlation(x[0], x[1]), r02 = correlation(x[0], x[2]);
    INFO("data " << r01 << " " << r02 << ", surrogate " << correlation(s[0], s[1]) << " " << correlation(s[0], s[2]));
    REQUIRE(std::fabs(r01) > 0.2);
    CHECK(correlation(s[0], s[1]) == Approx(r01).margin(0.1));
    CHECK(correlation(s[0], s[2]) == Approx(r02).margin(0.1));
    // and so does each column's autocorrelation
    std::vector<double> lagged(x[0].begin() + 5, x[0].end()), head(x[0].begin(), x[0].end() - 5);
    std::vector<double> slagged(s[0].begin() + 5, s[0].end()), shead(s[0].begin(), s[0].end() - 5);
    CHECK(correlation(shead, slagged) == Approx(correlation(head, lagged)).margin(0.05));
}

TEST_CASE("Lorenz-96 (N = 10) seen in three coordinates is deterministic where one coordinate is only weakly deterministic, its exponent not resolved", "[classify][multivariate]") {
    auto one = snake::lorenz96_twin(10);
    const Columns single = observe(*one, 0.05, 8000, {0}, 50);
    // the scalar embedding's limit: weakly deterministic, no exponent (not "noise")
    const Evidence scalar = classify_series(single[0], 0.05);
    INFO(scalar.reason);
    CHECK(scalar.label == Label::undetermined);
    CHECK(scalar.weak.below_all);
    CHECK_THAT(lyapunov_not_applicable(scalar), Catch::Contains("weakly deterministic"));
    auto three = snake::lorenz96_twin(10);
    const MultivariateEvidence ev = classify_multivariate(observe(*three, 0.05, 8000, {0, 3, 6}, 50), 0.05);
    INFO(ev.reason << "; exponent " << ev.lyapunov.exponent << ", dimension " << ev.lyapunov.dimension);
    // deterministic, a positive slope, but not resolved: chaos is not shown (undetermined)
    CHECK(ev.label == Label::undetermined);
    CHECK(ev.rule == snake::cls::Rule::unresolved);
    CHECK(ev.data_error < 0.8 * ev.surrogate_min);
    CHECK(ev.lyapunov.exponent > 0);
    CHECK(ev.delays.size() == 3);
    CHECK(ev.k01 > 0.9);
    // but a 6-dimensional attractor in 8000 points: the nearest neighbours are a few times
    // closer than unrelated points (3.3-6.2 in docs/classify.md), and the curve's slope (here
    // about 5x the exponent) is no exponent: none is shown
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::divergence);
    CHECK(ev.lyapunov.range < std::log(10.0));
    CHECK_FALSE(ev.lyapunov.resolved());
    CHECK_THAT(lyapunov_not_applicable(ev), Catch::Contains("not resolved") && Catch::Contains("times closer"));
    CHECK_THAT(ev.reason, Catch::Contains("not resolved"));
}

TEST_CASE("Lorenz seen in x and z: chaotic, the divergence's exponent resolved and checked with a delay more per column", "[classify][multivariate]") {
    // two of three coordinates: no model (their derivatives need y), so the divergence in the
    // mixed embedding, whose neighbours are close (a 2-dimensional attractor)
    auto lorenz = snake::lorenz_twin(0.001);
    const MultivariateEvidence ev = classify_multivariate(observe(*lorenz, 0.01, 5000, {0, 2}, 50), 0.01);
    auto ref = snake::lorenz_twin();
    const double want = benettin(*ref, 50, 0.5, 1000);
    INFO(ev.reason << "; exponent " << ev.exponent << " +- " << ev.uncertainty << ", with a delay more "
                   << ev.lyapunov.check_exponent << ", Benettin " << want);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::divergence);
    CHECK(ev.lyapunov.range > std::log(10.0));
    CHECK(ev.lyapunov.check_dimension == ev.lyapunov.dimension + 2);  // one delay more in each of two columns
    CHECK(ev.lyapunov.check_exponent == Approx(ev.exponent).epsilon(0.2));
    CHECK(ev.lyapunov.resolved());
    CHECK(lyapunov_not_applicable(ev).empty());
    CHECK(ev.exponent == Approx(want).epsilon(0.15));
}

TEST_CASE("Lorenz-96 (N = 40) seen in one coordinate is not called noise: time-irreversible, undetermined", "[classify][multivariate]") {
    // Its prediction error does not beat the surrogates' (a 27-dimensional attractor seen in
    // one coordinate), but it rises and falls at different rates, which no transformed linear
    // Gaussian process does.
    // (20,000 points, as in docs/classify.md's table; with 8000 the weak-determinism check
    // already says undetermined)
    auto l96 = snake::lorenz96_twin(40);
    const Columns single = observe(*l96, 0.05, 20000, {0}, 50);
    const Evidence ev = classify_series(single[0], 0.05);
    INFO(ev.reason);
    CHECK(ev.label == Label::undetermined);
    CHECK(ev.asymmetry_run);
    CHECK(ev.asymmetry.significant);
    CHECK(std::fabs(ev.asymmetry.z) > 10);
    CHECK_THAT(lyapunov_not_applicable(ev), Catch::Contains("time-irreversible"));
}

TEST_CASE("Lorenz-96 (N = 40) seen in three coordinates is not called noise: a column is time-irreversible", "[classify][multivariate]") {
    auto l96 = snake::lorenz96_twin(40);
    const MultivariateEvidence ev = classify_multivariate(observe(*l96, 0.05, 20000, {0, 13, 26}, 50), 0.05);
    INFO(ev.reason);
    CHECK(ev.label == Label::undetermined);
    CHECK(ev.asymmetry_run);
    CHECK(ev.asymmetry.significant);
    CHECK(ev.asymmetry.column < 3);
    CHECK_THAT(lyapunov_not_applicable(ev), Catch::Contains("time-irreversible"));
}

TEST_CASE("Lorenz-96 (N = 10) seen in every coordinate: chaotic and the model's exponent within 15 % of Benettin's", "[classify][multivariate]") {
    auto l96 = snake::lorenz96_twin(10);
    const MultivariateEvidence ev = classify_multivariate(observe(*l96, 0.05, 20000, all_coordinates(10), 50), 0.05);
    auto ref = snake::lorenz96_twin(10);
    const double want = benettin(*ref, 20, 0.2, 1500);
    INFO(ev.reason << "; " << ev.model.note << "; exponent " << ev.exponent << " +- " << ev.uncertainty << ", Benettin " << want);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::model);
    CHECK(ev.model.flow);
    CHECK(ev.model_guard);
    CHECK(ev.model_error < 0.1 * ev.model_surrogate_min);
    CHECK(ev.exponent == Approx(want).epsilon(0.15));
}

TEST_CASE("Lorenz-96 (N = 40) seen in every coordinate: chaotic and the model's exponent within 15 % of Benettin's", "[classify][multivariate]") {
    // Kaplan-Yorke dimension near 27: nearest neighbours are as far apart as the attractor is
    // wide, and only the model resolves the exponent (the divergence curve saturates at once)
    auto l96 = snake::lorenz96_twin(40);
    const MultivariateEvidence ev = classify_multivariate(observe(*l96, 0.05, 4000, all_coordinates(40), 50), 0.05);
    auto ref = snake::lorenz96_twin(40);
    const double want = benettin(*ref, 20, 0.2, 1500);
    INFO(ev.reason << "; " << ev.model.note << "; exponent " << ev.exponent << " +- " << ev.uncertainty << ", Benettin " << want
                   << ", divergence " << ev.lyapunov.exponent);
    CHECK(ev.label == Label::chaotic);
    CHECK(ev.exponent_method == snake::cls::ExponentMethod::model);
    CHECK(ev.model.fit.degree == 2);
    CHECK(ev.model_error < 0.1 * ev.model_surrogate_min);
    CHECK(ev.exponent == Approx(want).epsilon(0.15));
}

TEST_CASE("a coupled-map lattice seen at every site: chaotic and the exponent of Benettin's method", "[classify][multivariate]") {
    for (double eps : {0.1, 0.3}) {
        auto lattice = snake::coupled_map_lattice_twin(10, eps);
        const MultivariateEvidence ev = classify_multivariate(observe(*lattice, 1, 8000, all_coordinates(10), 1000), 1);
        auto ref = snake::coupled_map_lattice_twin(10, eps);
        const double want = benettin(*ref, 1000, 1, 20000);
        INFO("eps " << eps << ": " << ev.reason << "; " << ev.model.note << "; exponent " << ev.exponent << " +- " << ev.uncertainty
                    << ", Benettin " << want);
        CHECK(ev.label == Label::chaotic);
        CHECK(ev.exponent_method == snake::cls::ExponentMethod::model);
        CHECK_FALSE(ev.model.flow);
        CHECK(ev.exponent == Approx(want).epsilon(0.05));
    }
}

TEST_CASE("linear noise in three columns, and passed through a static nonlinearity, stays noise", "[classify][multivariate]") {
    const Columns red = linear_noise(8000, 1);
    MultivariateEvidence ev = classify_multivariate(red, 1.0);
    INFO(ev.reason);
    CHECK(ev.label == Label::noise);
    CHECK_THAT(lyapunov_not_applicable(ev), Catch::Contains("noise"));
    Columns cubed = red;
    for (auto& col : cubed)
        for (double& v : col) v = v * v * v;  // the classic false positive of surrogate tests without amplitude adjustment
    ev = classify_multivariate(cubed, 1.0);
    INFO(ev.reason);
    CHECK(ev.label == Label::noise);
}

TEST_CASE("two phase-shifted sines are periodic and bad input is refused", "[classify][multivariate]") {
    Columns x(2);
    for (int i = 0; i < 4000; ++i) {
        x[0].push_back(std::sin(0.05 * i));
        x[1].push_back(std::cos(0.05 * i) + 0.5 * std::sin(0.1 * i));
    }
    const MultivariateEvidence ev = classify_multivariate(x, 0.1);
    CHECK(ev.label == Label::periodic);
    CHECK_FALSE(ev.surrogates_run);
    CHECK_THROWS_AS(classify_multivariate({x[0], std::vector<double>(100, 1.0)}, 0.1), std::invalid_argument);
    CHECK_THROWS_AS(classify_multivariate({x[0], std::vector<double>(4000, 1.0)}, 0.1), std::invalid_argument);
    CHECK_THROWS_AS(classify_multivariate({}, 0.1), std::invalid_argument);
}
