// A subset of the published-flows benchmark (bench/classify_flows.cpp): the catalogue's
// equations give their authors' exponents by Benettin's method, and the classifier labels their
// first coordinate (50 samples per mean period, 400 mean periods) chaotic with the exponent
// within 25 %, Sprott O's phase-coherent chaos included (its sharp lines were taken for a
// quasiperiodic torus before a resolved exponent could overrule them).
#include "classify/testing/published_flows.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

#include "classify/model_tests/benettin.hpp"
#include "classify/labels/classify.hpp"
#include "classify/labels/evidence_report.hpp"
#include "classify/exponents/lyapunov.hpp"
#include "classify/labels/multivariate.hpp"

using namespace snake;

namespace {

const PublishedFlow& flow(const std::string& name) {
    for (const PublishedFlow& f : published_flows())
        if (f.name == name) return f;
    FAIL("no flow " << name);
    return published_flows().front();
}

std::vector<double> first_coordinate(const PublishedFlow& f, double dt, std::size_t n, double skip, double h) {
    OdeTwin s(f.field, f.start, dt / std::ceil(dt / h), f.name);
    s.advance_reference(skip);
    std::vector<double> x;
    for (std::size_t i = 0; i < n; ++i) {
        x.push_back(s.observable(false)[0]);
        s.advance_reference(dt);
    }
    return x;
}

/// The bench's reference (bench/classify_flows.cpp): the mean period of the first coordinate,
/// sampled every 0.01; the RK4 step P/400; Benettin's exponent over 2000 intervals of P/2.
struct Reference {
    double period, h, benettin;
};
Reference reference(const PublishedFlow& f) {
    const std::vector<double> fine = first_coordinate(f, 0.01, 100000, 200, 0.002);
    const double period = 0.01 * static_cast<double>(cls::mean_period(fine));
    const double h = std::min(0.01, period / 400);
    OdeTwin twin(f.field, f.start, h, f.name);
    return {period, h, largest_lyapunov(twin, 200 + 100 * period, period / 2, 2000).exponent};
}

}  // namespace

TEST_CASE("the catalogue holds at least 40 flows, each with a start of its dimension", "[classify][flows]") {
    CHECK(published_flows().size() >= 40);
    int hyper = 0;
    for (const PublishedFlow& f : published_flows()) {
        CHECK(f.start.size() == (f.hyperchaotic ? 4u : 3u));
        CHECK_FALSE(f.source.empty());
        std::vector<double> d;
        f.field(f.start, d);
        CHECK(d.size() == f.start.size());
        hyper += f.hyperchaotic;
    }
    CHECK(hyper >= 3);
}

TEST_CASE("published flows: Benettin gives the authors' exponents, the classifier labels them chaotic within 25 %",
          "[classify][flows]") {
    // the largest exponents their authors give (Sprott 1994's table; Lorenz: Sprott's 0.9056)
    const std::map<std::string, double> published = {
        {"Sprott B", 0.210}, {"Sprott O", 0.049}, {"Sprott J", 0.076}, {"Lorenz (10, 28, 8/3)", 0.9056}};
    for (const auto& [name, lambda] : published) {
        const PublishedFlow& f = flow(name);
        const auto [period, h, benettin] = reference(f);
        INFO(name << ": Benettin " << benettin << ", published " << lambda << ", mean period " << period);
        CHECK(benettin == Approx(lambda).epsilon(0.05));
        const double dt = period / 50;
        const cls::Evidence ev = cls::classify_series(first_coordinate(f, dt, 20000, 200 + 100 * period, h), dt);
        INFO(to_string(ev.label) << " because " << ev.reason << "; exponent " << ev.exponent << " (" << to_string(ev.exponent_method)
                                 << ")");
        CHECK(ev.label == cls::Label::chaotic);
        CHECK(exponent_status(ev).use == cls::ExponentUse::measured);
        CHECK(ev.exponent == Approx(benettin).epsilon(0.25));
        if (name == "Sprott O") CHECK(ev.lines_overruled);  // its lines are sharp at 400 periods
    }
}

TEST_CASE("a slope that depends on the embedding at the chosen dimension, with a plateau above it: Chen-Lee",
          "[classify][flows]") {
    // the false-neighbour dimension (3) gives a slope ten times too steep; 4, 5 and 6 delays
    // agree within 10 %, and Benettin's exponent is theirs
    const PublishedFlow& f = flow("Chen-Lee (5, -10, -0.38)");
    const auto [period, h, benettin] = reference(f);
    const double dt = period / 50;
    const cls::Evidence ev = cls::classify_series(first_coordinate(f, dt, 20000, 200 + 100 * period, h), dt);
    INFO(ev.reason << "; exponent " << ev.exponent << ", Benettin " << benettin);
    CHECK(ev.label == cls::Label::chaotic);
    CHECK(ev.exponent_method == cls::ExponentMethod::divergence);
    CHECK(ev.lyapunov.plateau_from == ev.dimension);
    CHECK(ev.lyapunov.dimension > ev.dimension);
    CHECK(ev.lyapunov.resolved());
    CHECK(ev.exponent == Approx(benettin).epsilon(0.10));
    CHECK(to_json(ev, "x").find("\"divergence_plateau_from\": " + std::to_string(ev.dimension)) != std::string::npos);
}

TEST_CASE("phase-coherent chaos observed in every coordinate: the model's exponent overrules the lines (Sprott O)",
          "[classify][flows][multivariate]") {
    const PublishedFlow& f = flow("Sprott O");
    const auto [period, h, benettin] = reference(f);
    const double dt = period / 50;
    OdeTwin s(f.field, f.start, dt / std::ceil(dt / h), f.name);
    s.advance_reference(200 + 100 * period);
    cls::Columns cols(3);
    for (int i = 0; i < 10000; ++i) {
        const auto o = s.observable(false);
        for (int c = 0; c < 3; ++c) cols[c].push_back(o[c]);
        s.advance_reference(dt);
    }
    const cls::MultivariateEvidence ev = cls::classify_multivariate(cols, dt);
    INFO(to_string(ev.label) << " because " << ev.reason << "; exponent " << ev.exponent << ", Benettin " << benettin);
    CHECK(ev.label == cls::Label::chaotic);
    CHECK(ev.exponent_method == cls::ExponentMethod::model);
    CHECK(ev.lines_overruled);
    CHECK(ev.exponent == Approx(benettin).epsilon(0.15));
}

TEST_CASE("sharp lines against a positive local-map exponent are undetermined, a limit cycle's stay periodic (Sprott L at 15 samples per period)",
          "[classify][flows]") {
    // Sprott L at 15 samples per mean period: 94 % of its power in the lines of a period-2 orbit,
    // the local maps' largest 0.086 and 0.073 above a zero second (the spans differ by 18 %):
    // was "periodic"; its exponent is 0.064
    const auto at_15 = [](const PublishedFlow& f, double period, double h) {
        const double dt = period / 15;
        return cls::classify_series(first_coordinate(f, dt, 6000, 200 + 100 * period, h), dt);
    };
    const PublishedFlow& l = flow("Sprott L");
    const std::vector<double> fine = first_coordinate(l, 0.01, 100000, 200, 0.002);
    const double period = 0.01 * static_cast<double>(cls::mean_period(fine));
    const cls::Evidence ev = at_15(l, period, std::min(0.01, period / 400));
    INFO(to_string(ev.label) << " because " << ev.reason);
    CHECK(ev.label == cls::Label::undetermined);
    CHECK(ev.rule == cls::Rule::contested_lines);
    CHECK_THAT(ev.reason, Catch::Contains("in sharp spectral lines") && Catch::Contains("positive exponent above the flow's zero one"));
    CHECK(exponent_status(ev).use == cls::ExponentUse::not_applicable);
    // a limit cycle (van der Pol, mu = 1; period 6.66) at the same sampling: its largest local-map
    // exponent is its zero one, the lines decide
    const PublishedFlow vdp{"van der Pol (1)", "test", [](const std::vector<double>& s, std::vector<double>& d) {
                                d = {s[1], (1 - s[0] * s[0]) * s[1] - s[0], 0.0};
                            },
                            {2, 0, 0}};
    const cls::Evidence cycle = at_15(vdp, 6.66, 0.01);
    INFO("van der Pol: " << to_string(cycle.label) << " because " << cycle.reason);
    CHECK(cycle.label == cls::Label::periodic);
}
