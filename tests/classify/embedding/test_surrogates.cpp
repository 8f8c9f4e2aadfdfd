// IAAFT surrogates (classify/embedding/surrogates.hpp): the same values, nearly the same amplitude
// spectrum, the order scrambled (a chaotic map's determinism gone), the same surrogate for the
// same seed, ties (and signed zeros) handled; and the embedding's lag (classify/embedding/embedding.hpp):
// choose_lag picks the first minimum of the mutual information as mutual_information gives it;
// the time-reversal asymmetry check: reversible noise (however transformed) passes, a
// dissipative flow and skewed-innovation noise do not.
#include "classify/embedding/embedding.hpp"
#include "classify/signal/fft.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"
#include "classify/embedding/surrogates.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace {
using namespace snake::cls;

std::vector<double> sorted(std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x;
}

/// RMS difference of the amplitude spectra over the RMS amplitude of a's.
double spectrum_mismatch(const std::vector<double>& a, const std::vector<double>& b) {
    const auto A = rfft(a), B = rfft(b);
    double d = 0, s = 0;
    for (std::size_t k = 1; k < A.size(); ++k) {
        const double x = std::abs(A[k]), y = std::abs(B[k]);
        d += (x - y) * (x - y);
        s += x * x;
    }
    return std::sqrt(d / s);
}

}  // namespace

TEST_CASE("an IAAFT surrogate keeps the values and the spectrum and destroys a map's determinism", "[classify]") {
    const std::vector<double> x = reference::logistic(4.0, 4096);
    const std::vector<double> s = iaaft(x, 3);
    CHECK(sorted(s) == sorted(x));  // exactly the same values
    CHECK(s != x);
    const double mismatch = spectrum_mismatch(x, s);
    INFO("amplitude spectrum mismatch " << mismatch);
    CHECK(mismatch < 0.02);
    // the logistic map's next value is a function of the last; the surrogate's is not
    const double data = prediction_error(x, 1, 1, 1, 0), surrogate = prediction_error(s, 1, 1, 1, 0);
    INFO("prediction error: series " << data << ", surrogate " << surrogate);
    CHECK(data < 0.01);
    CHECK(surrogate > 0.5);
}

TEST_CASE("an IAAFT surrogate of an oversampled flow keeps its spectrum closely", "[classify]") {
    const std::vector<double> x = reference::lorenz(8192, 0.01);
    const std::vector<double> s = iaaft(x, 11);
    CHECK(sorted(s) == sorted(x));
    const double mismatch = spectrum_mismatch(x, s);
    INFO("amplitude spectrum mismatch " << mismatch);
    CHECK(mismatch < 0.01);
}

TEST_CASE("IAAFT: the same seed gives the same surrogate, another seed another one", "[classify]") {
    const std::vector<double> x = reference::lorenz(2048, 0.01);
    CHECK(iaaft(x, 5) == iaaft(x, 5));
    CHECK(iaaft(x, 5) != iaaft(x, 6));
}

TEST_CASE("IAAFT with ties and signed zeros: a permutation of the values, the same every time", "[classify]") {
    // five levels, many equal values, and zeros of both signs (equal, as a sort sees them)
    std::mt19937 g(4);
    std::uniform_int_distribution<int> level(-2, 2);
    std::vector<double> x(3000);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int l = level(g);
        x[i] = l == 0 ? (i % 2 ? -0.0 : 0.0) : 0.5 * l;
    }
    const std::vector<double> s = iaaft(x, 9);
    CHECK(sorted(s) == sorted(x));
    CHECK(s == iaaft(x, 9));
    std::size_t zeros_x = 0, zeros_s = 0;
    for (double v : x) zeros_x += v == 0;
    for (double v : s) zeros_s += v == 0;
    CHECK(zeros_s == zeros_x);
}

TEST_CASE("choose_lag: the first minimum of the mutual information", "[classify]") {
    const std::vector<double> x = reference::lorenz(20000, 0.01);
    const std::size_t lag = choose_lag(x);
    INFO("lag " << lag);
    REQUIRE(lag > 2);
    // every lag before it lowers the mutual information, the next one raises it
    for (std::size_t l = 1; l < lag; ++l) CHECK(mutual_information(x, l + 1) < mutual_information(x, l));
    CHECK(mutual_information(x, lag + 1) > mutual_information(x, lag));
}

namespace {

std::vector<double> ar1(std::size_t n, double phi, unsigned seed, bool skewed) {
    std::mt19937 g(seed);
    std::normal_distribution<double> normal(0, 1);
    std::exponential_distribution<double> expo(1);
    std::vector<double> x(n);
    double v = 0;
    for (double& o : x) o = v = phi * v + (skewed ? expo(g) : normal(g));
    return x;
}

}  // namespace

TEST_CASE("time-reversal asymmetry of the ranks: no static transform changes it", "[classify]") {
    const std::vector<double> x = ar1(5000, 0.9, 2, false);
    std::vector<double> cubed = x, shifted = x;
    for (double& v : cubed) v = v * v * v;
    for (double& v : shifted) v = 3 * v + 10;
    const std::vector<std::size_t> taus = asymmetry_delays(12);
    CHECK(taus == std::vector<std::size_t>{1, 3, 6, 12});
    CHECK(rank_asymmetry(cubed, taus) == rank_asymmetry(x, taus));
    CHECK(rank_asymmetry(shifted, taus) == rank_asymmetry(x, taus));
    // reversed in time, the statistic changes sign
    std::vector<double> reversed(x.rbegin(), x.rend());
    const auto q = rank_asymmetry(x, taus), qr = rank_asymmetry(reversed, taus);
    for (std::size_t j = 0; j < taus.size(); ++j) CHECK(qr[j] == Approx(-q[j]).margin(1e-12));
}

TEST_CASE("time-reversal asymmetry: Gaussian noise however transformed is reversible, a flow and skewed noise are not", "[classify]") {
    for (unsigned seed : {1u, 2u, 3u}) {
        std::vector<double> red = ar1(8192, 0.95, seed, false), cubed = red, expo = red;
        for (double& v : cubed) v = v * v * v;
        for (double& v : expo) v = std::exp(v / 3);
        for (const auto* x : {&red, &cubed, &expo}) {
            const TimeAsymmetry a = time_asymmetry(surrogate_set(*x), 20);
            INFO("seed " << seed << ": Q(" << a.tau << ") = " << a.q << ", z = " << a.z);
            CHECK_FALSE(a.significant);
        }
    }
    // one coordinate of Lorenz-96 rises and falls at different rates (Lorenz's x(t) does not:
    // z = 0.16, its symmetry x -> -x)
    auto l96 = snake::lorenz96_twin(10);
    const std::vector<double> x0 = snake::sample_observable(*l96, 0.05, 8192, {0}, 50)[0];
    const TimeAsymmetry flow = time_asymmetry(surrogate_set(x0), choose_lag(x0));
    INFO("Lorenz-96 x_0: Q(" << flow.tau << ") = " << flow.q << ", z = " << flow.z);
    CHECK(flow.significant);
    const TimeAsymmetry lorenz = time_asymmetry(surrogate_set(reference::lorenz(8192, 0.01)), 18);
    INFO("Lorenz x: Q(" << lorenz.tau << ") = " << lorenz.q << ", z = " << lorenz.z);
    CHECK_FALSE(lorenz.significant);
    // a linear process driven by skewed noise is irreversible too (what the check cannot tell
    // from chaos: it leads to "undetermined", never to "chaotic")
    const TimeAsymmetry skewed = time_asymmetry(surrogate_set(ar1(8192, 0.9, 4, true)), 20);
    INFO("skewed AR(1): Q(" << skewed.tau << ") = " << skewed.q << ", z = " << skewed.z);
    CHECK(skewed.significant);
}
