// The labelling stages both paths share (classify/labels/label_stages.hpp): each stage decides or
// passes, the rule it decided by is the one the exponent's meaning follows, and the scalar
// and the multivariate path label a series they both see by the same stages.
#include "classify/labels/label_stages.hpp"

#include "classify/labels/classify.hpp"
#include "classify/labels/multivariate.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace snake::cls;

TEST_CASE("each stage decides its labels or passes to the next", "[classify][stages]") {
    const Thresholds th;
    CHECK_FALSE(settled_stage(false, "x"));
    REQUIRE(settled_stage(true, "settled"));
    CHECK(settled_stage(true, "settled")->label == Label::fixedpoint);
    CHECK(settled_stage(true, "settled")->rule == Rule::settled);

    CHECK_FALSE(line_stage(0.89, 1, th, false));
    CHECK_FALSE(line_stage(std::nan(""), 1, th, false));  // no share measured: no line verdict
    const auto periodic = line_stage(0.95, 1, th, false), quasi = line_stage(0.95, 2, th, true);
    REQUIRE(periodic);
    REQUIRE(quasi);
    CHECK(periodic->label == Label::periodic);
    CHECK_THAT(periodic->reason, Catch::Contains("95 % of the power") && Catch::Contains("1 independent frequency"));
    CHECK(quasi->label == Label::quasiperiodic);
    CHECK_THAT(quasi->reason, Catch::Contains("every column has at least 95 %") && Catch::Contains("2 independent frequencies"));

    LyapunovResult unresolved;
    unresolved.ok = true;
    unresolved.range = 1.0;  // neighbours only e times closer than unrelated pairs
    const ExponentChoice by_divergence{0.9, 0.05, ExponentMethod::divergence, 1000};
    // a positive exponent whose value is not resolved: chaos not shown, undetermined
    const Verdict not_shown = broadband_stage({true, "errors E"}, 0.3, by_divergence, unresolved);
    CHECK(not_shown.label == Label::undetermined);
    CHECK(not_shown.rule == Rule::unresolved);
    CHECK_THAT(not_shown.reason, Catch::Contains("chaos not shown") && Catch::Contains("(errors E)") &&
                                     Catch::Contains("but its value is not resolved"));
    CHECK(exponent_status(Rule::unresolved, 0, by_divergence, unresolved).use == ExponentUse::not_resolved);
    // resolved: chaotic
    LyapunovResult resolved = unresolved;
    resolved.range = 5.0;
    const Verdict chaotic = broadband_stage({true, "errors E"}, 0.3, by_divergence, resolved);
    CHECK(chaotic.label == Label::chaotic);
    CHECK(chaotic.rule == Rule::chaotic);
    // too short: undetermined, the periods counted
    const Verdict short_one = broadband_stage({true, "E"}, 0.3, {0.9, 0.05, ExponentMethod::divergence, 10}, resolved);
    CHECK(short_one.label == Label::undetermined);
    CHECK_THAT(short_one.reason, Catch::Contains("10 mean periods (at least 50 needed)"));
    // not stationary: a chaotic, unresolved or split verdict becomes undetermined; noise stays noise
    Stationarity drifting;
    drifting.tested = true;
    drifting.stationary = false;
    drifting.note = "not stationary: the RMS frequency varies";
    const Verdict moved = stationarity_stage(chaotic, drifting);
    CHECK(moved.label == Label::undetermined);
    CHECK(moved.rule == Rule::non_stationary);
    CHECK_THAT(moved.reason, Catch::Contains("chaos not shown: not stationary"));
    CHECK(stationarity_stage(not_shown, drifting).rule == Rule::non_stationary);
    CHECK(exponent_status(Rule::non_stationary, 0, by_divergence, resolved).use == ExponentUse::not_applicable);
    Stationarity untested;
    CHECK(stationarity_stage(chaotic, untested).rule == Rule::chaotic);
    drifting.stationary = true;
    CHECK(stationarity_stage(chaotic, drifting).rule == Rule::chaotic);
    const Verdict split = broadband_stage({true, "E"}, 0.3, {0.01, 0.05, ExponentMethod::model, 1000}, unresolved);
    CHECK(split.rule == Rule::split);
    CHECK_THAT(split.reason, Catch::Contains("30 % in lines"));
    const Verdict noise = broadband_stage({false, "E"}, 0.3, by_divergence, unresolved);
    CHECK(noise.label == Label::noise);
    CHECK(noise.rule == Rule::surrogates);
    // no better predicted than its surrogates, but predicted to 0.1 %: a smooth signal, no noise
    const Verdict smooth = broadband_stage({false, "E", 0.001}, 0.3, by_divergence, unresolved);
    CHECK(smooth.label == Label::undetermined);
    CHECK(smooth.rule == Rule::smooth);
    CHECK_THAT(smooth.reason, Catch::Contains("not noise: predicted to 0.1 % of its variance") && Catch::Contains("(E)"));
    CHECK(broadband_stage({false, "E", 0.5}, 0.3, by_divergence, unresolved).label == Label::noise);
    CHECK(broadband_stage({false, "E", kNoiseMinError}, 0.3, by_divergence, unresolved).label == Label::noise);
    CHECK(broadband_stage({true, "E", 0.001}, 0.3, by_divergence, resolved).label == Label::chaotic);  // only for the non-deterministic
    // no better predicted, but smooth (noise 1e-6 of its spread) and shorter than 50 mean
    // periods: too short to tell noise; rough, or long enough: noise
    const ExponentChoice short_record{0.1, 0.5, ExponentMethod::divergence, 3};
    const Verdict short_smooth = broadband_stage({false, "E", 0.6, 1e-6}, 0.3, short_record, unresolved);
    CHECK(short_smooth.label == Label::undetermined);
    CHECK(short_smooth.rule == Rule::smooth);
    CHECK_THAT(short_smooth.reason, Catch::Contains("not shown to be noise") && Catch::Contains("3 mean periods long") &&
                                        Catch::Contains("at least 50 needed") && Catch::Contains("(E)"));
    CHECK(broadband_stage({false, "E", 0.6, 0.01}, 0.3, short_record, unresolved).label == Label::noise);  // rough
    CHECK(broadband_stage({false, "E", 0.6}, 0.3, short_record, unresolved).label == Label::noise);  // no level (not oversampled)
    CHECK(broadband_stage({false, "E", 0.6, 1e-6}, 0.3, {0.1, 0.5, ExponentMethod::divergence, kMinMeanPeriods}, unresolved).label ==
          Label::noise);  // long enough for the test
    drifting.stationary = false;
    CHECK(stationarity_stage(noise, drifting).rule == Rule::surrogates);
}

TEST_CASE("sharp lines are contested by local maps that find a positive exponent above the zero one", "[classify][stages]") {
    const Verdict lines{Label::periodic, Rule::lines, "94 % of the power in sharp spectral lines, 1 independent frequency"};
    snake::cls::JacobianExponent maps;
    maps.status = snake::cls::JacobianExponent::Status::span_dependent;
    maps.at_lag.exponents = {0.0865, 0.002, -1.0};
    maps.at_half_lag.exponents = {0.073, 0.001, -1.1};
    maps.at_lag.span = 4;
    maps.at_half_lag.span = 2;
    const auto contested = contested_lines_stage(lines, maps, 3.38);
    REQUIRE(contested);
    CHECK(contested->label == Label::undetermined);
    CHECK(contested->rule == Rule::contested_lines);
    CHECK_THAT(contested->reason, Catch::StartsWith(lines.reason) && Catch::Contains("0.0865 and 0.073 per time unit over 4 and 2 samples"));
    CHECK_FALSE(contested_lines_stage(lines, maps, 0.5));  // 0.036 e-folds per period: a torus' neutral drift
    for (auto status : {snake::cls::JacobianExponent::Status::accepted, snake::cls::JacobianExponent::Status::no_zero_exponent,
                        snake::cls::JacobianExponent::Status::not_positive, snake::cls::JacobianExponent::Status::not_tried})
        CHECK_FALSE(contested_lines_stage(lines, [&] { auto m = maps; m.status = status; return m; }(), 3.38));
}

TEST_CASE("a noise verdict is revisited: weak determinism first, then time irreversibility", "[classify][stages]") {
    const Verdict noise{Label::noise, Rule::surrogates, "noise"};
    WeakDeterminism weak;
    TimeAsymmetry asymmetry;
    NoiseRevisit checks;
    checks.weak = &weak;
    checks.asymmetry = &asymmetry;
    checks.surrogates = 19;
    CHECK(revisit_noise(noise, checks).rule == Rule::surrogates);  // neither found anything
    asymmetry.significant = true;
    asymmetry.z = 9;
    checks.whose = "column 2 has ";
    const Verdict irreversible = revisit_noise(noise, checks);
    CHECK(irreversible.label == Label::undetermined);
    CHECK(irreversible.rule == Rule::time_irreversible);
    CHECK_THAT(irreversible.reason, Catch::Contains("time-irreversible: column 2 has Q(") && Catch::Contains("19 time-reversible"));
    weak.below_all = true;
    CHECK(revisit_noise(noise, checks).rule == Rule::weak_determinism);
    // a verdict other than noise is not revisited
    const Verdict chaotic{Label::chaotic, Rule::chaotic, "c"};
    CHECK(revisit_noise(chaotic, checks).rule == Rule::chaotic);
}

TEST_CASE("what the exponent is follows from the rule, not from the words of a message", "[classify][stages]") {
    LyapunovResult resolved;
    resolved.ok = true;
    resolved.range = 5.0;
    LyapunovResult unresolved = resolved;
    unresolved.range = 1.0;
    const ExponentChoice divergence{0.9, 0.05, ExponentMethod::divergence, 1000}, model{0.9, 0.05, ExponentMethod::model, 1000};
    CHECK(exponent_status(Rule::chaotic, 0, divergence, resolved).use == ExponentUse::measured);
    CHECK(exponent_status(Rule::chaotic, 0, divergence, resolved).why.empty());
    CHECK(exponent_status(Rule::chaotic, 0, divergence, unresolved).use == ExponentUse::not_resolved);
    CHECK(exponent_status(Rule::chaotic, 0, model, unresolved).use == ExponentUse::measured);  // the model needs no neighbours
    // fewer than kMinMeanPeriods: the divergence and the local maps are not resolved, the model is
    const ExponentChoice short_divergence{0.9, 0.05, ExponentMethod::divergence, 25}, short_maps{0.9, 0.05, ExponentMethod::local_maps, 25},
        short_model{0.9, 0.05, ExponentMethod::model, 25}, long_maps{0.9, 0.05, ExponentMethod::local_maps, 50};
    const ExponentStatus too_short = exponent_status(Rule::chaotic, 0, short_divergence, resolved);
    CHECK(too_short.use == ExponentUse::not_resolved);
    CHECK(too_short.why == "not resolved: the series holds 25 mean periods (at least 50 needed); observe a longer series");
    CHECK(exponent_status(Rule::chaotic, 0, short_maps, unresolved).why == too_short.why);
    CHECK(exponent_status(Rule::chaotic, 0, short_model, unresolved).use == ExponentUse::measured);
    CHECK(exponent_status(Rule::chaotic, 0, long_maps, unresolved).use == ExponentUse::measured);  // its own checks, not the divergence's
    for (Rule r : {Rule::settled, Rule::lines, Rule::split, Rule::weak_determinism, Rule::time_irreversible, Rule::surrogates,
                   Rule::smooth, Rule::contested_lines}) {
        const ExponentStatus s = exponent_status(r, 2, divergence, resolved);
        CHECK(s.use == ExponentUse::not_applicable);
        CHECK_FALSE(s.why.empty());
    }
    CHECK(exponent_status(Rule::lines, 2, divergence, resolved).why == "line spectrum, 2 independent frequencies");
    CHECK(std::string(to_string(ExponentMethod::model)) == "model");
    CHECK(std::string(to_string(ExponentMethod::divergence)) == "divergence");
    CHECK(std::string(to_string(ExponentMethod::local_maps)) == "local_maps");
}

TEST_CASE("the scalar and the multivariate path decide by the same stages", "[classify][stages]") {
    // a sine and a settled exponential: the same rule either way, and the same words
    std::vector<double> sine(4000), settled(4000);
    for (std::size_t i = 0; i < sine.size(); ++i) {
        sine[i] = std::sin(0.05 * static_cast<double>(i));
        settled[i] = std::exp(-0.01 * static_cast<double>(i));
    }
    const Evidence s1 = classify_series(sine, 0.1);
    const MultivariateEvidence m1 = classify_multivariate({sine}, 0.1);
    CHECK(s1.rule == Rule::lines);
    CHECK(m1.rule == Rule::lines);
    CHECK(s1.label == m1.label);
    CHECK_THAT(m1.reason, Catch::Contains("in sharp spectral lines") && Catch::Contains("1 independent frequency"));
    CHECK_THAT(s1.reason, Catch::Contains("in sharp spectral lines") && Catch::Contains("1 independent frequency"));
    const Evidence s2 = classify_series(settled, 0.1);
    const MultivariateEvidence m2 = classify_multivariate({settled}, 0.1);
    CHECK(s2.rule == Rule::settled);
    CHECK(m2.rule == Rule::settled);
    CHECK(exponent_status(s2).why == exponent_status(m2).why);
}
