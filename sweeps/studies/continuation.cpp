#include "sweeps/studies/continuation.hpp"

#include "base/json.hpp"
#include "base/format.hpp"

#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/studies/study_cases.hpp"

#include "base/thread_count.hpp"

#include <cmath>

namespace snake {

namespace {

constexpr double kSampleEvery = 0.01;  // s

void check(const std::vector<SimSpec>& cases, const ContinuationSpec& c) {
    check_study("continuation", c, cases, "k and a are set for every wheel", [](const SimSpec& s) { return s; });
}

void apply(Simulation& sim, const std::string& parameter, double value, const SimSpec& spec) {
    if (parameter == "slope") {
        sim.set_slope(value);
        return;
    }
    double k = used_value(*find_parameter("k"), spec), a = used_value(*find_parameter("a"), spec);
    (parameter == "k" ? k : a) = value;
    sim.set_drive(k, a);
}

// Runs `seconds` and measures the last `window` of it.
ContinuationPoint measure(Simulation& sim, double seconds, double window) {
    const double dt = sim.spec().numerics.dt;
    const long long total = std::llround(seconds / dt), w = std::min(total, std::llround(window / dt));
    const long long every = std::max(1LL, std::llround(kSampleEvery / dt));
    for (long long i = 0; i < total - w; ++i) sim.step();
    double omega = 0, vx = 0, speed = 0;
    long long n = 0, wheel_samples = 0;
    for (long long i = 0; i < w; ++i) {
        sim.step();
        if ((i + 1) % every != 0) continue;
        for (int k = 0; k < sim.wheels(); ++k) omega += std::fabs(sim.wheel(k).omega);
        wheel_samples += sim.wheels();
        double pos[3], vel[3];
        sim.centre_of_mass(pos, vel);
        vx += vel[0];
        speed += std::hypot(vel[0], vel[1]);
        ++n;
    }
    sim.advance(0);  // the health check
    ContinuationPoint p;
    p.time = sim.time();
    p.diverged = sim.status() != RunStatus::ok;
    p.mean_abs_omega = wheel_samples ? omega / static_cast<double>(wheel_samples) : 0;
    p.v_slope = n ? vx / static_cast<double>(n) : 0;
    p.speed = n ? speed / static_cast<double>(n) : 0;
    return p;
}

}  // namespace

std::vector<SpecError> ContinuationSpec::validate() const {
    std::vector<SpecError> e;
    if (parameter != "slope" && parameter != "k" && parameter != "a") {
        e.push_back({"parameter", "expected \"slope\", \"k\" or \"a\" (what a running train can change), not '" + parameter + "'"});
        return e;
    }
    if (!std::isfinite(start) || !std::isfinite(stop)) e.push_back({"values", "from and to must be finite"});
    if (!(step > 0) || !std::isfinite(step)) e.push_back({"step", "must be > 0"});
    if (e.empty() && std::fabs(stop - start) / step > 1e5) e.push_back({"values", "more than 100000 values"});
    for (double v : {start, stop})
        if (std::isfinite(v))
            if (const std::string why = check_parameter(*find_parameter(parameter), v); !why.empty()) {
                e.push_back({"values", parameter + ": " + why});
                break;
            }
    for (const auto& [name, v] : {std::pair{"warmup", warmup}, {"settle", settle}, {"window", window}})
        if (!(v > 0) || !(v <= 1e7)) e.push_back({name, "must be > 0 and <= 1e7 (seconds, as a run's duration)"});
    if (window > settle || window > warmup) e.push_back({"window", "must not be longer than settle and warmup"});
    if (!(record >= 0 && record <= 1e6)) e.push_back({"record", "must be >= 0 and <= 1e6 s"});
    return e;
}

std::vector<std::pair<double, int>> continuation_values(const ContinuationSpec& c) {
    std::vector<std::pair<double, int>> out;
    const double dir = c.stop >= c.start ? 1.0 : -1.0;
    const long long n = std::llround(std::floor(std::fabs(c.stop - c.start) / c.step + 1e-9));
    for (long long i = 0; i <= n; ++i) out.emplace_back(c.start + dir * static_cast<double>(i) * c.step, 0);
    if (c.there_and_back)
        for (long long i = n - 1; i >= 0; --i) out.emplace_back(c.start + dir * static_cast<double>(i) * c.step, 1);
    return out;
}

std::vector<std::vector<ContinuationPoint>> run_continuations(const std::vector<SimSpec>& cases,
                                                              const ContinuationSpec& c, int threads,
                                                              std::vector<ContinuationRun>* runs) {
    check(cases, c);
    const auto values = continuation_values(c);
    const double ramp = c.warmup + c.settle * static_cast<double>(values.size() - 1);  // s
    const bool recording = runs && c.record > 0;
    if (recording) runs->assign(cases.size(), {});
    std::vector<std::vector<ContinuationPoint>> out(cases.size());
    const auto n = static_cast<long long>(cases.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(thread_count(threads))
    for (long long ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        SimSpec start = cases[i];
        find_parameter(c.parameter)->set(start, values.front().first);
        if (recording) {  // the run's length: the ramp, then the recorded stretch
            start.numerics.duration = ramp + c.record;
            start.numerics.transient = ramp;
        }
        Simulation sim(start);
        for (std::size_t j = 0; j < values.size(); ++j) {
            if (j > 0) apply(sim, c.parameter, values[j].first, start);
            ContinuationPoint p = measure(sim, j == 0 ? c.warmup : c.settle, c.window);
            p.value = values[j].first;
            p.leg = values[j].second;
            out[i].push_back(p);
            if (p.diverged) break;
        }
        if (recording) {
            ContinuationRun& r = (*runs)[i];
            r.spec = start;
            find_parameter(c.parameter)->set(r.spec, out[i].back().value);
            if (sim.status() == RunStatus::ok) {
                r.record = sim.run();  // from the end of the ramp
            } else {
                r.record.status = sim.status();
                r.record.message = sim.message();
            }
        }
    }
    return out;
}

std::string to_json(const ContinuationPoint& p) {
    return JsonObject()
        .add("value", p.value)
        .add("leg", p.leg ? "back" : "out")
        .add("time", p.time)
        .add("mean_abs_omega", p.mean_abs_omega)
        .add("v_slope", p.v_slope)
        .add("speed", p.speed)
        .add("diverged", p.diverged)
        .str();
}

std::string tsv_columns(const ContinuationPoint& p) {
    return exact(p.value) + "\t" + (p.leg ? "back" : "out") + "\t" + exact(p.time) + "\t" + exact(p.mean_abs_omega) + "\t" +
           exact(p.v_slope) + "\t" + exact(p.speed) + "\t" + (p.diverged ? "1" : "0");
}

std::string continuation_text_header(const std::string& parameter) {
    return strprintf("  %-8s %-5s %10s %12s %10s\n", parameter.c_str(), "leg", "t [s]", "|omega| r/s", "v_up m/s");
}

std::string to_text(const ContinuationPoint& p) {
    return strprintf("  %-8.4g %-5s %10.1f %12.3f %10.4f%s\n", p.value, p.leg ? "back" : "out", p.time, p.mean_abs_omega,
                     p.v_slope, p.diverged ? "  diverged" : "");
}

std::string ramp_flags(const ContinuationSpec& c) {
    return "--parameter " + c.parameter + " --from " + exact(c.start) + " --to " + exact(c.stop) + " --step " +
           exact(c.step) + " --warmup " + exact(c.warmup) + " --settle " + exact(c.settle) + " --window " +
           exact(c.window) + (c.there_and_back ? "" : " --one-way");
}

}  // namespace snake
