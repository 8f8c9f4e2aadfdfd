// Local and global bifurcations: the Hopf point in closed form against the eigenvalues,
// the route HB < SHE < HE for a = 1.5, and the one-step heteroclinic for a = 0.95.
#include "engine/wheel/bifurcations.hpp"
#include "engine/wheel/cycles.hpp"
#include "engine/wheel/fixpoints.hpp"

#include <catch2/catch.hpp>

using namespace snake::wheel;

TEST_CASE("Hopf point of the x = 0 fixpoint for a = 1.5 is k_H = 70/38", "[wheel]") {
    Params p;
    p.a = 1.5;  // tau = 0.2, I = 0.25, f = 0.5 (the paper's)
    const double kh = hopf_k(p);
    CHECK(kh == Approx(70.0 / 38.0).epsilon(1e-12));
    CHECK(std::fabs(kh - 1.8421052631578947) < 1e-6);
    // The eigenvalues agree: the complex pair crosses the imaginary axis at k_H.
    auto lead = [&](double k) {
        Params q = p;
        q.k = k;
        return classify(q, State(0.0, M_PI / 2, 0.0)).eigenvalues[0];
    };
    CHECK(lead(kh * (1 - 1e-6)).real() < 0);
    CHECK(lead(kh * (1 + 1e-6)).real() > 0);
    CHECK(std::fabs(lead(kh).real()) < 1e-8);
    CHECK(std::fabs(lead(kh).imag()) > 1.0);  // a Hopf, not a real crossing
    Params low;
    low.a = 0.95;
    CHECK(std::isnan(hopf_k(low)));
}

TEST_CASE("route to locomotion for a = 1.5: HB < SHE < HE", "[wheel]") {
    Params p;
    p.a = 1.5;
    const double hb = hopf_k(p);
    const auto cs = route_connections(1.5);
    REQUIRE(cs.size() == 2);
    const Crossing she = connection_k(p, cs[0], 0.5, 50), he = connection_k(p, cs[1], 0.5, 50);
    REQUIRE(she.found);
    REQUIRE(he.found);
    INFO("HB " << hb << "  SHE " << she.k << "  HE " << he.k);
    CHECK(hb < she.k);
    CHECK(she.k < he.k);
    // Values pinned (docs/wheel_theory.md): SHE 2.6921379, HE 4.6775479.
    CHECK(she.k == Approx(2.6921379).epsilon(1e-6));
    CHECK(he.k == Approx(4.6775479).epsilon(1e-6));
    // Between HB and SHE a stable forth-and-back cycle (mean omega 0), above HE a stable
    // rotating one (locomotion), in between neither.
    p.k = 0.5 * (hb + she.k);
    const Cycle lib = settle_librating(p, M_PI / 2);
    REQUIRE(lib.converged);
    CHECK(lib.stable);
    CHECK(lib.mean_omega == 0.0);
    CHECK(lib.omega_max > 0.1);
    p.k = 0.5 * (she.k + he.k);
    CHECK(!settle_rotating(p).converged);
    p.k = 1.2 * he.k;
    const Cycle rot = settle_rotating(p);
    REQUIRE(rot.converged);
    CHECK(rot.stable);
    CHECK(rot.mean_omega > 0.5);
}

TEST_CASE("a = 0.95: the heteroclinic k and the end of the rotating cycle", "[wheel]") {
    Params p;
    p.a = 0.95;
    const auto cs = route_connections(0.95);
    REQUIRE(cs.size() == 1);
    const Crossing het = connection_k(p, cs[0], 1, 60);
    REQUIRE(het.found);
    INFO("k_het " << het.k);
    // The convention of wheel_model.hpp (I explicit, I = 0.25, f = 0.5) gives 20.692; the
    // paper quotes 19.66 (docs/wheel_theory.md).
    CHECK(het.k == Approx(20.692080).epsilon(1e-6));
    // The stable rotating cycle, followed down in k, ends in a saddle-node of cycles.
    p.k = 25;
    const Cycle c = settle_rotating(p, 20);
    REQUIRE(c.converged);
    REQUIRE(c.stable);
    ContinuationOptions opt;
    opt.k_min = 1;
    opt.k_max = 40;
    const Branch b = continue_cycle(p, c, -1, opt);
    REQUIRE(b.folds.size() == 1);
    INFO("saddle-node of cycles at k = " << b.folds[0]);
    CHECK(b.folds[0] == Approx(10.7122).epsilon(1e-4));
    CHECK(b.folds[0] < het.k);
    // stable above the fold, unstable after it
    bool turned = false;
    for (const Cycle& q : b.points) {
        if (q.k <= b.folds[0] + 1e-9) turned = true;
        if (!turned && q.k > b.folds[0] + 0.1) CHECK(q.stable);
        if (turned && q.k > b.folds[0] + 0.1) CHECK(!q.stable);
    }
    CHECK(turned);
    // Below the fold no rotating cycle remains: a rotating start stops.
    p.k = 10.0;
    CHECK(!settle_rotating(p, 20).converged);
}
