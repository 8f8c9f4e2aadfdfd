// The isolated wheel's vector field: analytic Jacobian and symmetries.
#include "engine/wheel/flow.hpp"
#include "engine/wheel/model.hpp"

#include <catch2/catch.hpp>

using namespace snake::wheel;

TEST_CASE("the analytic Jacobian equals finite differences of the vector field", "[wheel]") {
    for (double a : {0.5, 0.95, 1.5, 3.0})
        for (const State& s : {State(0.3, 0.7, -2.0), State(-0.9, 2.5, 4.0), State(0.0, -1.2, 0.1), State(1.0, 0.0, 0.0)}) {
            Params p;
            p.a = a;
            p.k = 7.5;
            const Jac j = jacobian(p, s);
            Jac fd;
            for (int c = 0; c < 3; ++c) {
                State hp = s, hm = s;
                const double h = 1e-6;
                hp[c] += h;
                hm[c] -= h;
                fd.col(c) = (field(p, hp) - field(p, hm)) / (2 * h);
            }
            INFO("a = " << a << " s = " << s.transpose());
            CHECK((j - fd).cwiseAbs().maxCoeff() < 1e-7 * (1 + j.cwiseAbs().maxCoeff()));
        }
}

TEST_CASE("the Jacobian at phi = pi/2 is the paper's Eq. 6 with k and f per I", "[wheel]") {
    Params p;
    p.a = 1.5;
    p.k = 2.0;
    const Jac j = jacobian(p, State(0.0, M_PI / 2, 0.0));
    CHECK(j(0, 0) == Approx(-1 / p.tau));
    CHECK(j(0, 1) == Approx(-1 / p.tau));
    CHECK(j(2, 0) == Approx(p.k * p.a / p.I));
    CHECK(j(2, 1) == Approx(p.k / p.I));
    CHECK(j(2, 2) == Approx(-p.f / p.I));
}

TEST_CASE("(phi and omega) -> (-phi and -omega) maps trajectories onto trajectories", "[wheel]") {
    Params p;
    p.a = 1.2;
    p.k = 6.0;
    const State s0(0.4, 0.9, 3.0);
    std::vector<State> a, b;
    integrate(p, s0, 5.0, nullptr, {}, 0.05, &a);
    integrate(p, mirror(s0), 5.0, nullptr, {}, 0.05, &b);
    REQUIRE(a.size() == b.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (mirror(a[i]) - b[i]).cwiseAbs().maxCoeff());
    CHECK(worst < 1e-8);
}

TEST_CASE("the integrator locates a section crossing and is accurate", "[wheel]") {
    // k = 0, f > 0: omega decays exponentially, omega(t) = omega0 exp(-f t / I), phi = phi0 + omega0 I/f (1 - e^..)
    Params p;
    p.k = 0;
    const State s0(0.0, 0.0, 2.0);
    const double target = 0.5;
    Event ev{[target](const State& s) { return s[1] - target; }, +1, 0};
    const FlowResult r = integrate(p, s0, 10.0, &ev);
    REQUIRE(r.hit);
    const double rate = p.f / p.I;
    const double t_exact = -std::log(1 - target * rate / 2.0) / rate;
    CHECK(r.t == Approx(t_exact).epsilon(1e-9));
    CHECK(r.end[1] == Approx(target).epsilon(1e-12));
    CHECK(r.end[2] == Approx(2.0 * std::exp(-rate * t_exact)).epsilon(1e-9));
}
