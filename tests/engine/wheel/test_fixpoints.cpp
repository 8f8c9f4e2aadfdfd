// Fixpoints of the isolated wheel: the pitchfork at a_c = 1, and stability as the
// eigenvalues say, checked by integration from perturbed starts.
#include "engine/wheel/fixpoints.hpp"
#include "engine/wheel/flow.hpp"

#include <catch2/catch.hpp>

using namespace snake::wheel;

namespace {
int count_in(const std::vector<Fixpoint>& fps, double lo, double hi) {
    int n = 0;
    for (const auto& f : fps) n += f.s[1] > lo && f.s[1] < hi;
    return n;
}
}  // namespace

TEST_CASE("a_c = 1: one fixpoint around phi = +-pi/2 for a <= 1 and three for a > 1", "[wheel]") {
    for (double a : {0.5, 0.95, 1.0}) {
        Params p;
        p.a = a;
        const auto fps = fixpoints(p);
        INFO("a = " << a);
        CHECK(fps.size() == 4);
        CHECK(count_in(fps, 0.01, M_PI - 0.01) == 1);   // phi = pi/2
        CHECK(count_in(fps, -M_PI + 0.01, -0.01) == 1); // phi = -pi/2
        CHECK(self_consistent_x(a) == 0.0);
    }
    for (double a : {1.01, 1.5, 3.0}) {
        Params p;
        p.a = a;
        const auto fps = fixpoints(p);
        INFO("a = " << a);
        CHECK(fps.size() == 8);
        CHECK(count_in(fps, 0.01, M_PI - 0.01) == 3);
        CHECK(count_in(fps, -M_PI + 0.01, -0.01) == 3);
        const double xs = self_consistent_x(a);
        CHECK(std::tanh(a * xs) == Approx(xs).epsilon(1e-14));
        CHECK(xs > 0);
    }
}

TEST_CASE("phi = 0 and pi are always stable and x = 0 is a saddle for a <= 1", "[wheel]") {
    for (double k : {0.5, 5.0, 50.0}) {
        Params p;
        p.a = 0.95;
        p.k = k;
        for (const auto& fp : fixpoints(p)) {
            INFO("k = " << k << " phi = " << fp.s[1] << " " << to_string(fp.type));
            if (std::fabs(std::sin(fp.s[1])) < 1e-12) CHECK(fp.stable());
            else {
                CHECK(fp.type == FixType::saddle);
                CHECK(fp.unstable_dim == 1);
            }
        }
    }
}

TEST_CASE("stationary solutions are stable exactly where the eigenvalues say", "[wheel]") {
    for (double a : {0.95, 1.5})
        for (double k : {1.0, 1.7, 2.0, 4.0, 12.0}) {
            Params p;
            p.a = a;
            p.k = k;
            for (const auto& fp : fixpoints(p)) {
                if (fp.type == FixType::nonhyperbolic) continue;
                // Perturb along several directions; a stable point pulls every start back,
                // an unstable one lets some start leave.
                double worst_end = 0;
                for (const State& d : {State(1, 0, 0), State(0, 1, 0), State(0, 0, 1), State(0.5, -0.5, 0.7)}) {
                    const FlowResult r = integrate(p, fp.s + 1e-4 * d.normalized(), 200.0);
                    worst_end = std::max(worst_end, (r.end - fp.s).norm());
                }
                INFO("a = " << a << " k = " << k << " phi = " << fp.s[1] << ": " << to_string(fp.type) << ", worst end "
                            << worst_end);
                if (fp.stable()) CHECK(worst_end < 1e-6);
                else CHECK(worst_end > 1e-2);
            }
        }
}
