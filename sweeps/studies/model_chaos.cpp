#include "sweeps/studies/model_chaos.hpp"

#include "base/json.hpp"
#include "engine/simulation.hpp"

#include "base/format.hpp"
#include "base/spelling.hpp"
#include "sweeps/studies/robot_twin.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace snake {

namespace {
constexpr Spellings<ModelVerdict, 3> kVerdictWords = {{
    {ModelVerdict::chaotic, "chaotic"},
    {ModelVerdict::regular, "regular"},
    {ModelVerdict::undetermined, "undetermined"},
}};
}  // namespace

const char* to_string(ModelVerdict v) { return spelling(kVerdictWords, v); }
bool model_verdict_from_string(const std::string& word, ModelVerdict& v) { return parse_spelling(kVerdictWords, word, v); }

std::vector<SpecError> ModelChaosOptions::validate() const {
    std::vector<SpecError> e;
    const auto seconds = [&](const char* name, double v, bool zero_ok) {
        if (!std::isfinite(v) || !(zero_ok ? v >= 0 : v > 0)) e.push_back({name, zero_ok ? "must be >= 0 (seconds)" : "must be > 0 (seconds)"});
    };
    seconds("interval", interval, false);
    seconds("span", span, true);
    seconds("settle", settle, true);
    seconds("spacing", spacing, false);
    seconds("min_horizon", min_horizon, false);
    seconds("max_horizon", max_horizon, false);
    if (!(d0 > 0 && d0 < 1)) e.push_back({"d0", "must be > 0 and < 1"});
    if (pairs < 3 || pairs > 1000) e.push_back({"pairs", "expected an integer from 3 to 1000"});
    if (deltas.empty()) e.push_back({"deltas", "at least one distance"});
    for (double d : deltas)
        if (!(d > 0 && d < 1)) e.push_back({"deltas", "each must be > 0 and < 1"});
    if (!std::isfinite(positive) || positive < 0) e.push_back({"positive", "must be >= 0 (1/s)"});
    return e;
}

ModelChaosResult model_chaos_tests(const SimSpec& spec, const ModelChaosOptions& o, const SimulationState* start) {
    if (const auto errors = o.validate(); !errors.empty()) throw InvalidSpec("model tests: " + errors.front().text());
    const auto wall0 = std::chrono::steady_clock::now();
    ModelChaosResult r;
    r.run_seconds = spec.numerics.duration;
    RobotTwin twin(spec, start);
    r.norm = twin.norm();

    BenettinOptions b;
    b.transient = start ? 0 : spec.numerics.transient;
    b.interval = o.interval;
    b.d0 = o.d0;
    const double span = o.span > 0 ? o.span : spec.numerics.duration - spec.numerics.transient;
    b.intervals = std::max(4, static_cast<int>(std::lround(span / o.interval)));
    b.settle = static_cast<int>(std::lround(o.settle / o.interval));
    r.lyapunov = largest_lyapunov(twin, b);
    r.simulated = b.transient + r.lyapunov.simulated;
    const BenettinResult& l = r.lyapunov;
    if (!l.healthy || l.intervals == 0)
        r.exponent_verdict = ModelVerdict::undetermined;
    else
        r.exponent_verdict = l.exponent > o.positive && l.exponent > 2 * l.uncertainty ? ModelVerdict::chaotic : ModelVerdict::regular;

    if (o.cross_distance && l.healthy && l.intervals > 0) {
        CrossDistanceOptions c;
        c.deltas = o.deltas;
        c.pairs = o.pairs;
        c.spacing = o.spacing;
        double dmin = o.deltas.empty() ? 1e-8 : o.deltas.front();
        for (double d : o.deltas) dmin = std::min(dmin, d);
        c.horizon = horizon_for(r.exponent_verdict == ModelVerdict::chaotic ? l.exponent : 0.0, dmin,
                                std::min(o.min_horizon, o.max_horizon), o.max_horizon);
        r.cross = cross_distance_test(twin, c);
        r.cross_run = true;
        r.simulated += r.cross.simulated;
    }
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

double model_chaos_simulated(const SimSpec& spec, const ModelChaosOptions& o, bool from_start) {
    const double span = o.span > 0 ? o.span : spec.numerics.duration - spec.numerics.transient;
    double s = (from_start ? spec.numerics.transient : 0) + 2 * (o.settle + std::max(span, 4 * o.interval));
    if (o.cross_distance)
        s += o.pairs * (static_cast<double>(o.deltas.size()) + 1) * o.max_horizon + (o.pairs - 1) * o.spacing;
    return s;
}

void add_model_chaos(const ModelChaosResult& r, out::RunData& run) {
    const BenettinResult& l = r.lyapunov;
    run.attrs["model_lyapunov"] = l.exponent;
    run.attrs["model_lyapunov_uncertainty"] = l.uncertainty;
    run.attrs["model_lyapunov_last_half"] = l.last_half;
    run.attrs["model_lyapunov_converged"] = static_cast<std::int64_t>(l.converged);
    run.attrs["model_lyapunov_intervals"] = static_cast<std::int64_t>(l.intervals);
    run.attrs["model_exponent_verdict"] = std::string(to_string(r.exponent_verdict));
    run.attrs["model_norm"] = r.norm;
    run.attrs["model_simulated_seconds"] = r.simulated;
    if (!l.note.empty()) run.attrs["model_lyapunov_note"] = l.note;
    out::Array running{"model_lyapunov_running", l.running, l.running.size(), 1, false, "1/s",
                       "running estimate of the largest Lyapunov exponent after each renormalization", {}};
    run.arrays.push_back(running);
    if (r.cross_run) {
        const CrossDistanceResult& c = r.cross;
        run.attrs["model_cross_nu"] = c.nu;
        run.attrs["model_cross_correlation"] = c.correlation;
        run.attrs["model_cross_horizon"] = c.horizon;
        run.attrs["model_cross_pairs"] = static_cast<std::int64_t>(c.pairs);
        run.attrs["model_cross_label"] = c.label;
        std::vector<double> table;
        for (std::size_t i = 0; i < c.distance.size(); ++i) {
            table.push_back(c.deltas[i]);
            table.push_back(c.distance[i]);
        }
        run.arrays.push_back(out::Array{"model_cross_distance", table, c.distance.size(), 2, false, "",
                                        "cross-distance D(delta) after the horizon (Wernecke, Sandor, Gros 2017)",
                                        {"delta", "distance"}});
    }
}

std::string to_text(const ModelChaosResult& r) {
    const BenettinResult& l = r.lyapunov;
    char buf[512];
    std::string s;
    std::snprintf(buf, sizeof buf, "model_lyapunov  %.4f +- %.4f 1/s (last half %.4f, %s, %d intervals)\n",
                  l.exponent, l.uncertainty, l.last_half, l.converged ? "converged" : "NOT converged", l.intervals);
    s += buf;
    s += "model_exponent  " + std::string(to_string(r.exponent_verdict)) + (l.note.empty() ? "" : " (" + l.note + ")") + "\n";
    if (r.cross_run) {
        const CrossDistanceResult& c = r.cross;
        std::snprintf(buf, sizeof buf, "cross_distance  nu %.3f  C %.3f  (%d pairs, horizon %.1f s)\n", c.nu,
                      c.correlation, c.pairs, c.horizon);
        s += buf;
        s += "cross_label     " + (c.label.empty() ? std::string("undetermined (") + c.note + ")" : c.label) + "\n";
    }
    std::snprintf(buf, sizeof buf, "model_cost      %.0f s simulated for a %.0f s run (%.1fx), %.1f s wall\n",
                  r.simulated, r.run_seconds, r.simulated / r.run_seconds, r.wall_seconds);
    s += buf;
    s += "model_norm      " + r.norm + "\n";
    return s;
}

std::string to_json(const ModelChaosResult& r) {
    const BenettinResult& l = r.lyapunov;
    JsonObject o;
    o.add("lyapunov", JsonObject()
                          .add("exponent", l.exponent)
                          .add("uncertainty", l.uncertainty)
                          .add("last_half", l.last_half)
                          .add("converged", l.converged)
                          .add("intervals", l.intervals)
                          .add("verdict", to_string(r.exponent_verdict))
                          .add("note", l.note));
    if (r.cross_run) {
        const CrossDistanceResult& c = r.cross;
        o.add("cross_distance", JsonObject()
                                    .add("nu", c.nu)
                                    .add("correlation", c.correlation)
                                    .add("horizon", c.horizon)
                                    .add("pairs", c.pairs)
                                    .add("label", json_if(!c.label.empty(), c.label))
                                    .add("deltas", c.deltas)
                                    .add("distance", c.distance)
                                    .add("note", c.note));
    } else {
        o.add("cross_distance", Json::null());
    }
    return o.add("norm", r.norm)
        .add("run_seconds", r.run_seconds)
        .add("simulated_seconds", r.simulated)
        .add("wall_seconds", r.wall_seconds)
        .str();
}

}  // namespace snake
