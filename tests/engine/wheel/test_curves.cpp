// The (a, k) curves of the isolated wheel pass through the one-parameter values wherever both
// exist: a connection curve's points are the bisection of bifurcations.hpp at their a, the
// Hopf curve the closed form, the fold curve the fold of the rotating branch continued in k
// at that a (diagram.hpp); and the curves meet where the theory says they do.
#include "engine/wheel/curves.hpp"

#include "engine/wheel/bifurcations.hpp"
#include "engine/wheel/diagram.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace snake::wheel;

namespace {
const CurveSet& curves() {
    static const CurveSet s = [] {
        CurveOptions o;
        o.a_from = 0.8;
        o.a_to = 1.6;
        o.da = 0.05;
        return wheel_curves(Params{}, o);
    }();
    return s;
}
const Curve& named(const std::string& name) {
    for (const Curve& c : curves().curves)
        if (c.name == name) return c;
    FAIL("no curve " << name);
    return curves().curves.front();
}
}  // namespace

// One test case (one process under CTest) for the three checks of the curves: they share the
// curves, computed once (6 s), and Catch2 runs each section on its own.
TEST_CASE("the curves of the a-k plane pass through the one-parameter values and the closed forms and meet where the theory says", "[wheel]") {
    SECTION("every connection curve passes through the one-parameter values at its points") {
        for (const char* name : {"het", "SHE", "HE"}) {
            const Curve& c = named(name);
            INFO(name << ": " << c.end);
            REQUIRE(c.points.size() >= 5);
            for (std::size_t i = 0; i < c.points.size(); i += 4) {
                Params p;
                p.a = c.points[i].a;
                Connection conn;
                for (const Connection& x : route_connections(p.a))
                    if (x.name == name) conn = x;
                const Crossing one = connection_k(p, conn, 0.01, 100, 1e-9);
                REQUIRE(one.found);
                CHECK(c.points[i].k == Approx(one.k).epsilon(1e-6));
            }
        }
    }

    SECTION("the Hopf curve is the closed form and the fold curve the fold of the one-parameter diagram") {
        const Curve& hb = named("HB");
        for (const CurvePoint& q : hb.points) {
            Params p;
            p.a = q.a;
            CHECK(q.k == Approx(q.a > 1 ? hopf_k(p) : p.f / p.tau));
        }
        const Curve& snc = named("SNC");
        INFO(snc.end);
        REQUIRE(snc.points.size() >= 4);
        // where the one-parameter diagram finds the fold from its rotating start (a = 0.8 it does
        // not: its start at 1.3 k_het settles at rest; the curve gets there by continuation)
        for (const double a : {0.95, 1.1}) {
            const CurvePoint* q = &snc.points.front();
            for (const CurvePoint& c : snc.points)
                if (std::fabs(c.a - a) < std::fabs(q->a - a)) q = &c;
            Params p;
            p.a = q->a;
            const Diagram d = bifurcation_diagram(p, DiagramOptions{});
            REQUIRE(!d.branches.empty());
            REQUIRE(!d.branches.front().second.folds.empty());
            CHECK(q->k == Approx(d.branches.front().second.folds.front()).epsilon(1e-4));
        }
    }

    SECTION("the curves meet where the theory puts them: HB, SHE and the pitchfork at (1, f/tau)") {
        const Curve& she = named("SHE");
        CHECK(she.points.back().a == Approx(1.002));
        CHECK(she.points.back().k == Approx(2.5).epsilon(0.01));  // the SHE curve comes down to k = f/tau = 2.5
        const Curve& het = named("het");
        const Curve& he = named("HE");
        CHECK(het.points.back().k == Approx(he.points.back().k).epsilon(0.15));  // they join across a = 1
        // the fold ends on the HE curve (a saddle-node heteroclinic point)
        const Curve& snc = named("SNC");
        CHECK(snc.points.back().k == Approx(curve_k(he, snc.points.back().a)).epsilon(0.01));
        bool point = false;
        for (const SpecialPoint& s : curves().points) point = point || s.name == "HB-SHE-pitchfork";
        CHECK(point);
        // the regions sample each phase
        std::string phases;
        for (const Region& r : curves().regions) phases += r.phase + ";";
        CHECK_THAT(phases, Catch::Contains("back-and-forth") && Catch::Contains("rotating;") && Catch::Contains("bistable"));
        const std::string json = to_json(curves());
        CHECK_THAT(json, Catch::Contains("{\"name\": \"SHE\", \"points\": [[1.6, "));
    }
}

#include "base/constants.hpp"
#include "engine/wheel/fixpoints.hpp"
#include "engine/wheel/flow.hpp"

namespace {
/// The phase a start settles in: after 300 time units, over the last 100, "rotating" if the
/// mean omega is above 0.5, "back-and-forth" if omega still swings by more than 0.1, else "rest".
std::string settles(const Params& p, const State& s0) {
    std::vector<State> samples;
    FlowOptions opt;
    opt.abs_tol = opt.rel_tol = 1e-9;
    opt.max_step = 0.05;
    integrate(p, s0, 300, nullptr, {}, 0.05, &samples, opt);
    double sum = 0, lo = 1e300, hi = -1e300;
    const std::size_t from = samples.size() * 2 / 3;
    for (std::size_t i = from; i < samples.size(); ++i) {
        sum += samples[i][2];
        lo = std::min(lo, samples[i][2]);
        hi = std::max(hi, samples[i][2]);
    }
    const double mean = sum / static_cast<double>(samples.size() - from);
    return std::fabs(mean) > 0.5 ? "rotating" : hi - lo > 0.1 ? "back-and-forth" : "rest";
}

/// What the curves say a start from rest at the saddle does at (a, k) (the paper's route),
/// and whether a fast rotation survives ("rotating" above the fold of the rotating cycles, or
/// above the connection where there is no fold; else "no rotation": it comes to rest or
/// swings, the stable fixpoints at 0 and pi and the librating cycle coexist); "" where a curve lies within 8 % of k (or a is
/// within 0.03 of a_c): cells a curve crosses are not judged.
std::pair<std::string, std::string> expected(const CurveSet& s, double a, double k) {
    const auto at = [&](const char* name) {
        for (const Curve& c : s.curves)
            if (c.name == name) return curve_k(c, a);
        return std::nan("");
    };
    std::vector<double> near = {at("het"), at("HB"), at("SHE"), at("HE"), at("SNC")};
    if (std::fabs(a - 1) < 0.03) return {"", ""};
    for (double v : near)
        if (std::isfinite(v) && std::fabs(k - v) < 0.08 * v) return {"", ""};
    const double snc = at("SNC");
    if (a < 1) {
        const double het = at("het");
        if (!std::isfinite(het)) return {"", ""};
        // where the fold curve was not traced, a fast rotation's fate is not judged
        return {k > het ? "rotating" : "rest", std::isfinite(snc) ? (k > snc ? "rotating" : "no rotation") : ""};
    }
    const double hb = at("HB"), she = at("SHE"), he = at("HE");
    if (!std::isfinite(hb) || !std::isfinite(she) || !std::isfinite(he)) return {"", ""};
    const std::string route = k < hb ? "rest" : k < she ? "back-and-forth" : k < he ? "rest" : "rotating";
    const double lowest_rotation = std::isfinite(snc) ? snc : he;
    return {route, k > lowest_rotation ? "rotating" : "no rotation"};
}
}  // namespace

TEST_CASE("a grid of direct integrations settles in the phase the curves assign to its cell", "[wheel][slow]") {
    CurveOptions o;
    const CurveSet s = wheel_curves(Params{}, o);
    int judged = 0, agree = 0;
    std::string misses;
    for (int i = 0; i < 15; ++i) {
        const double a = 0.6 + 1.4 * i / 14;
        for (int j = 0; j < 16; ++j) {
            const double k = 0.7 * std::pow(100 / 0.7, j / 15.0);
            const auto [route, fast] = expected(s, a, k);
            if (route.empty()) continue;
            Params p;
            p.a = a;
            p.k = k;
            // from rest at the saddle the route starts from (phi = pi/2 for a <= 1, acos x* for a > 1), nudged
            const double xs = a > 1 ? self_consistent_x(a) : 0.0, phi = a > 1 ? std::acos(xs) : snake::kPi / 2;
            const std::string got_route = settles(p, State(xs, phi + 1e-3, 0.0));
            // a fast rotation: the energy of the rod's torque scale, k ~ I omega^2 / 2, and then some
            const std::string got_fast = settles(p, State(0.0, 0.0, std::max(10.0, 1.5 * std::sqrt(2 * k / p.I))));
            ++judged;
            if (got_route == route && (fast.empty() || got_fast == fast || (fast == "no rotation" && got_fast != "rotating")))
                ++agree;
            else misses += "\n  a = " + std::to_string(a) + ", k = " + std::to_string(k) + ": from the saddle " +
                           got_route + " (curves: " + route + "), from a fast rotation " + got_fast + " (curves: " + fast + ")";
        }
    }
    INFO(judged << " cells judged, " << agree << " agree" << misses);
    CHECK(judged > 120);
    CHECK(agree == judged);
}
