#include "sweeps/studies/critical_k.hpp"

#include "base/format.hpp"
#include "base/json.hpp"

#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/studies/study_cases.hpp"

#include "base/thread_count.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

namespace snake {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSampleEvery = 0.01;  // s, omega is averaged over samples this far apart

double param(const SimSpec& s, const char* name) { return used_value(*find_parameter(name), s); }

SimSpec with_k(const SimSpec& base, double k) {
    SimSpec s = base;
    find_parameter("k")->set(s, k);
    return s;
}


// One bisection round's points in (lo, hi]: a fixed three, so results do not depend on threads.
std::vector<double> interior_points(double lo, double hi) {
    return {lo + 0.25 * (hi - lo), lo + 0.5 * (hi - lo), lo + 0.75 * (hi - lo)};
}

// Narrows (lo, hi] to the first moving point among the evaluated ones (sorted by k).
void narrow(double& lo, double& hi, const std::vector<std::pair<double, bool>>& evaluated) {
    double below = lo;
    for (const auto& [k, moves] : evaluated) {
        if (moves) {
            hi = k;
            lo = below;
            return;
        }
        below = k;
    }
    lo = below;  // none moved: k_c lies above the last point
}

struct Trial {
    std::size_t case_index;
    double k;
    OmegaWindows omega;
};

// The points of case i in this round's trials, with whether the train moved at each (a
// start trial: started; a continuation trial: holds its cycle).
std::vector<std::pair<double, bool>> evaluated(const std::vector<Trial>& trials, std::size_t i, const KcCriterion& c,
                                               bool start) {
    std::vector<std::pair<double, bool>> ev;
    for (const Trial& t : trials)
        if (t.case_index == i) ev.emplace_back(t.k, start ? t.omega.started(c) : t.omega.holds(c));
    return ev;
}

template <class Run>
void run_parallel(std::vector<Trial>& trials, int threads, Run run) {
    const auto n = static_cast<long long>(trials.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long i = 0; i < n; ++i) trials[static_cast<std::size_t>(i)].omega = run(trials[static_cast<std::size_t>(i)]);
}

// Tells the caller's callback where the search stands, one call at a time (the
// continuation's steps come from the threads that run its cases), with the totals so far.
class Reporter {
public:
    Reporter(const KcProgressCallback& callback, std::size_t cases) : callback_(callback), cases_(cases) {}
    void operator()(KcProgress::Phase phase, int round, std::size_t searching, double widest, double k, long long trials,
                    double simulated) {
        std::lock_guard<std::mutex> lock(m_);
        trials_ += trials;
        simulated_ += simulated;
        if (!callback_) return;
        callback_(KcProgress{phase, round, searching, cases_, widest, k, trials_, simulated_});
    }
    void count(long long trials, double simulated) {
        std::lock_guard<std::mutex> lock(m_);
        trials_ += trials;
        simulated_ += simulated;
    }

private:
    const KcProgressCallback& callback_;
    std::size_t cases_;
    std::mutex m_;
    long long trials_ = 0;
    double simulated_ = 0;
};

// The widest bracket among the cases still narrowing (NaN: none).
double widest_of(const std::vector<bool>& active, const std::vector<double>& lo, const std::vector<double>& hi) {
    double w = kNaN;
    for (std::size_t i = 0; i < active.size(); ++i)
        if (active[i] && !(hi[i] - lo[i] <= w)) w = hi[i] - lo[i];
    return w;
}

void check(const std::vector<SimSpec>& cases, const KcOptions& o) {
    check_study("kc", o, cases, "k is searched, a is one value for every wheel",
                [&](const SimSpec& s) { return with_k(s, o.k_hi); });
}

// k_c(start) of every case, rounds of independent runs from rest.
void find_start(const std::vector<SimSpec>& cases, const KcOptions& o, int threads, std::vector<KcResult>& out,
                Reporter& report) {
    const KcCriterion& c = o.criterion;
    std::vector<double> lo(cases.size(), o.k_lo), hi(cases.size(), o.k_hi);
    std::vector<bool> active(cases.size(), true);
    auto run = [&](const Trial& t) {
        Simulation sim(with_k(cases[t.case_index], t.k));
        return mean_abs_omega_ahead(sim, c.trial, c.window);
    };
    for (int round = 0;; ++round) {
        std::vector<Trial> trials;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            if (!active[i]) continue;
            std::vector<double> ks = interior_points(lo[i], hi[i]);
            if (round == 0) {  // the ends too: is there a k_c in the interval at all?
                ks.insert(ks.begin(), lo[i]);
                ks.push_back(hi[i]);
            }
            for (double k : ks) trials.push_back({i, k, {}});
        }
        if (trials.empty()) break;
        run_parallel(trials, threads, run);
        for (std::size_t i = 0; i < cases.size(); ++i) {
            if (!active[i]) continue;
            std::vector<std::pair<double, bool>> ev = evaluated(trials, i, c, true);
            KcBracket& b = out[i].start;
            b.trials += static_cast<int>(ev.size());
            b.simulated += c.trial * static_cast<double>(ev.size());
            if (round == 0 && ev.front().second) {
                b.note = "moving already at k_lo = " + std::to_string(o.k_lo);
                active[i] = false;
                continue;
            }
            if (round == 0 && !ev.back().second) {
                b.note = "not moving up to k_hi = " + std::to_string(o.k_hi);
                active[i] = false;
                continue;
            }
            if (round == 0) ev.erase(ev.begin());  // lo is known not to move
            narrow(lo[i], hi[i], ev);
            if (hi[i] - lo[i] <= o.tol) active[i] = false;
        }
        report(KcProgress::Phase::start, round + 1, static_cast<std::size_t>(std::count(active.begin(), active.end(), true)),
               widest_of(active, lo, hi), kNaN, static_cast<long long>(trials.size()),
               c.trial * static_cast<double>(trials.size()));
    }
    for (std::size_t i = 0; i < cases.size(); ++i) {
        KcBracket& b = out[i].start;
        b.below = b.found() ? lo[i] : kNaN;
        b.above = b.found() ? hi[i] : kNaN;
    }
}

// The continuation of one case: from a moving start at k0, down by `step` until the train
// stops. Returns the ks at which it still moved, after k0 (the schedule to replay).
std::vector<double> descend(const SimSpec& spec, double k0, const KcOptions& o, KcBracket& b, Reporter& report,
                            std::size_t descending) {
    const KcCriterion& c = o.criterion;
    const double a = param(spec, "a");
    Simulation sim(with_k(spec, k0));
    mean_abs_omega_ahead(sim, c.trial, c.window);  // moves: k0 is k_c(start)'s upper end
    b.simulated += c.trial;
    std::vector<double> schedule;
    double k = k0;
    for (int i = 1;; ++i) {
        const double next = k0 - i * o.cycle_step;
        if (next < o.k_lo) {
            b.note = "still moving at k_lo = " + std::to_string(o.k_lo);
            break;
        }
        sim.set_drive(next, a);
        const OmegaWindows m = mean_abs_omega_ahead(sim, c.settle, c.window);
        ++b.trials;
        b.simulated += c.settle;
        report(KcProgress::Phase::continuation, i, descending, kNaN, next, 1, c.settle + (i == 1 ? c.trial : 0.0));
        if (!m.holds(c)) {
            b.below = next;
            b.above = k;
            break;
        }
        schedule.push_back(next);
        k = next;
    }
    return schedule;
}

// The state at the end of the last moving value of the continuation (bit-identical replay).
std::unique_ptr<Simulation> replay(const SimSpec& spec, double k0, const std::vector<double>& schedule,
                                   const KcCriterion& c) {
    auto sim = std::make_unique<Simulation>(with_k(spec, k0));
    mean_abs_omega_ahead(*sim, c.trial, c.window);
    for (double k : schedule) {
        sim->set_drive(k, param(spec, "a"));
        mean_abs_omega_ahead(*sim, c.settle, c.window);
    }
    return sim;
}

void find_cycle(const std::vector<SimSpec>& cases, const KcOptions& o, int threads, std::vector<KcResult>& out,
                Reporter& report) {
    const KcCriterion& c = o.criterion;
    const auto n = static_cast<long long>(cases.size());
    const auto descending = static_cast<std::size_t>(
        std::count_if(out.begin(), out.end(), [](const KcResult& r) { return r.start.found(); }));
    std::vector<std::unique_ptr<Simulation>> base(cases.size());
    std::vector<double> base_time(cases.size(), 0);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long ii = 0; ii < n; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        KcBracket& b = out[i].cycle;
        if (!out[i].start.found()) {
            b.note = "no k_c(start) to continue from";
            continue;
        }
        const double k0 = out[i].start.above;
        const std::vector<double> schedule = descend(cases[i], k0, o, b, report, descending);
        if (!b.found()) continue;
        base[i] = replay(cases[i], k0, schedule, c);
        base_time[i] = base[i]->time();
        b.simulated += base_time[i];
        report.count(0, base_time[i]);  // the replay: no step of its own
    }
    std::vector<bool> active(cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) active[i] = out[i].cycle.found() && out[i].cycle.above - out[i].cycle.below > o.tol;
    auto run = [&](const Trial& t) {
        std::unique_ptr<Simulation> sim = base[t.case_index]->clone();
        sim->set_drive(t.k, param(cases[t.case_index], "a"));
        return mean_abs_omega_ahead(*sim, c.settle, c.window);
    };
    for (int round = 1;; ++round) {
        std::vector<Trial> trials;
        for (std::size_t i = 0; i < cases.size(); ++i)
            if (active[i])
                for (double k : interior_points(out[i].cycle.below, out[i].cycle.above)) trials.push_back({i, k, {}});
        if (trials.empty()) break;
        run_parallel(trials, threads, run);
        for (std::size_t i = 0; i < cases.size(); ++i) {
            if (!active[i]) continue;
            std::vector<std::pair<double, bool>> ev = evaluated(trials, i, c, false);
            KcBracket& b = out[i].cycle;
            b.trials += static_cast<int>(ev.size());
            b.simulated += (base_time[i] + c.settle) * static_cast<double>(ev.size());
            narrow(b.below, b.above, ev);
            if (b.above - b.below <= o.tol) active[i] = false;
        }
        std::vector<double> lo, hi;
        for (const KcResult& r : out) {
            lo.push_back(r.cycle.below);
            hi.push_back(r.cycle.above);
        }
        double simulated = 0;
        for (const Trial& t : trials) simulated += base_time[t.case_index] + c.settle;
        report(KcProgress::Phase::cycle, round, static_cast<std::size_t>(std::count(active.begin(), active.end(), true)),
               widest_of(active, lo, hi), kNaN, static_cast<long long>(trials.size()), simulated);
    }
    for (KcResult& r : out)
        if (!r.cycle.found()) r.cycle.below = r.cycle.above = kNaN;
}

}  // namespace

double OmegaWindows::extrapolated(double ahead, double window) const {
    if (!(last > 0) || !(previous > 0) || last >= previous) return last;  // NaN stays NaN
    return last * std::pow(last / previous, ahead / window);
}

OmegaWindows mean_abs_omega_ahead(Simulation& sim, double seconds, double window) {
    const double dt = sim.spec().numerics.dt;
    const long long total = std::llround(seconds / dt), w = std::min(total / 2, std::llround(window / dt));
    const long long every = std::max(1LL, std::llround(kSampleEvery / dt));
    for (long long i = 0; i < total - 2 * w; ++i) sim.step();
    double sum[2] = {0, 0};
    long long samples[2] = {0, 0};
    for (long long i = 0; i < 2 * w; ++i) {
        sim.step();
        if ((i + 1) % every != 0) continue;
        const int which = i < w ? 0 : 1;
        for (int k = 0; k < sim.wheels(); ++k) sum[which] += std::fabs(sim.wheel(k).omega);
        samples[which] += sim.wheels();
    }
    sim.advance(0);  // the health check that advance() does after its steps
    if (sim.status() != RunStatus::ok) return {kNaN, kNaN};  // diverged: neither moving nor at rest
    auto mean = [&](int j) { return samples[j] > 0 ? sum[j] / static_cast<double>(samples[j]) : 0.0; };
    return {mean(0), mean(1)};
}

std::vector<KcResult> find_kc(const std::vector<SimSpec>& cases, const KcOptions& options,
                              const KcProgressCallback& progress) {
    check(cases, options);
    const int threads = thread_count(options.threads);
    std::vector<KcResult> out(cases.size());
    Reporter report(progress, cases.size());
    find_start(cases, options, threads, out, report);
    if (options.cycle) {
        find_cycle(cases, options, threads, out, report);
    } else {
        for (KcResult& r : out) r.cycle = KcBracket{kNaN, kNaN, 0, 0, "not searched"};
    }
    return out;
}

std::vector<SpecError> KcOptions::validate() const {
    std::vector<SpecError> e;
    if (!(k_lo >= 0 && k_hi > k_lo && std::isfinite(k_hi))) e.push_back({"k_lo", "the search interval needs 0 <= k_lo < k_hi"});
    else if (const std::string why = check_parameter(*find_parameter("k"), k_hi); !why.empty())
        e.push_back({"k_hi", "k: " + why});
    if (!(tol > 0) || !std::isfinite(tol)) e.push_back({"tol", "must be > 0"});
    if (!(cycle_step > 0) || !std::isfinite(cycle_step)) e.push_back({"cycle_step", "must be > 0"});
    const KcCriterion& c = criterion;
    // Limits a double and the time limit can serve: a bisection of at most kMaxBisections steps
    // (a bracket narrower than that is below the resolution of k in a double, or hours of
    // trials), a continuation of at most kMaxCycleSteps steps, and every time as long as a
    // run's duration may be.
    const double width = k_hi - k_lo;
    if (tol > 0 && std::isfinite(tol) && width > 0 && std::isfinite(width) && std::log2(width / tol) > kMaxBisections)
        e.push_back({"tol", "must be at least (k_hi - k_lo) / 2^" + std::to_string(kMaxBisections) + " = " + exact(width / std::ldexp(1.0, kMaxBisections)) +
                                " N (a finer bracket is beyond k's resolution)"});
    if (cycle_step > 0 && std::isfinite(cycle_step) && width > 0 && std::isfinite(width) && width / cycle_step > kMaxCycleSteps)
        e.push_back({"cycle_step", "must be at least (k_hi - k_lo) / " + exact(kMaxCycleSteps) + " = " +
                                       exact(width / kMaxCycleSteps) + " N"});
    for (const auto& [name, v] : {std::pair<const char*, double>{"trial", c.trial}, {"settle", c.settle}, {"window", c.window},
                                  {"horizon", c.horizon}})
        if (v > kMaxTrialSeconds) e.push_back({name, "must be at most " + exact(kMaxTrialSeconds) + " s (as a run's duration)"});
    if (!(c.window > 0 && c.trial >= 2 * c.window && c.settle >= 2 * c.window && std::isfinite(c.trial) &&
          std::isfinite(c.settle)))
        e.push_back({"window", "must be > 0 and at most half a trial and half a settle"});
    if (!(c.horizon >= 0 && std::isfinite(c.horizon))) e.push_back({"horizon", "must be >= 0 s"});
    if (!(c.hold >= 0 && c.hold <= 1)) e.push_back({"hold", "must be in [0, 1]"});
    if (!(c.moving_omega > 0) || !std::isfinite(c.moving_omega)) e.push_back({"moving_omega", "must be > 0 rad/s"});
    return e;
}

std::string to_json(const KcBracket& b) {
    return JsonObject()
        .add("value", b.found() ? b.value() : NAN)
        .add("below", b.below)
        .add("above", b.above)
        .add("trials", b.trials)
        .add("simulated_s", b.simulated)
        .add("note", json_if(!b.found(), b.note))
        .str();
}

namespace {

/// v with the decimals that resolve a bracket `width` wide (`extra` more than its first
/// significant digit), trailing zeros cut: 0.10375000000000001 in a bracket of 0.00125 is
/// 0.10375. Not finite: "nan" (the TSV's missing value, as pandas and numpy read it).
std::string bracket_number(double v, double width, int extra) {
    if (!std::isfinite(v)) return "nan";
    if (!(width > 0) || !std::isfinite(width)) return exact(v);
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(width))) + extra, 0, 15);
    std::string s = strprintf("%.*f", decimals, v);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s;
}

double width(const KcBracket& b) { return b.above - b.below; }

}  // namespace

std::string to_text(const KcBracket& b) {
    if (!b.found()) return "not found: " + b.note;
    const double w = width(b);
    return bracket_number(b.value(), w, 1) + " N in (" + bracket_number(b.below, w, 2) + ", " + bracket_number(b.above, w, 2) +
           "] N";
}

namespace {

/// The criterion's and the search's numbers as `kc --json` names them, each with its unit: one
/// table for criterion_json and kc_units_json.
struct CriterionField {
    const char* key;
    double value;
    const char* unit;
};
std::vector<CriterionField> criterion_fields(const KcOptions& o) {
    const KcCriterion& c = o.criterion;
    return {{"moving_omega", c.moving_omega, "rad/s"}, {"horizon_s", c.horizon, "s"}, {"hold", c.hold, "1"},
            {"window_s", c.window, "s"},           {"trial_s", c.trial, "s"},      {"settle_s", c.settle, "s"},
            {"cycle_step", o.cycle_step, "N"},      {"tol", o.tol, "N"}};
}

}  // namespace

std::string criterion_json(const KcOptions& o) {
    JsonObject j;
    for (const CriterionField& f : criterion_fields(o)) j.add(f.key, f.value);
    return j.str();
}

void add_kc_units(JsonObject& u) {
    u.add("value", "N").add("below", "N").add("above", "N").add("simulated_s", "s");  // a bracket's (to_json)
    for (const CriterionField& f : criterion_fields(KcOptions{})) u.add(f.key, f.unit);
}

std::string criterion_text(const KcOptions& o) {
    const KcCriterion& c = o.criterion;
    return "moving: mean |omega| of all wheels over the last " + exact(c.window) + " s above " + exact(c.moving_omega) +
           " rad/s; from rest: still above it " + exact(c.horizon) + " s later at its trend from the " + exact(c.window) +
           " s before; continuation: at least " + exact(c.hold) + " of the " + exact(c.window) + " s before";
}

std::string to_text(const KcResult& r, const KcOptions& o) {
    return strprintf("  k_c(start)  %s   (runs from rest, %d trials of %s s)\n", to_text(r.start).c_str(), r.start.trials,
                     exact(o.criterion.trial).c_str()) +
           strprintf("  k_c(cycle)  %s   (continuation down in steps of %s N, %s s each, then bisection; %d trials)\n",
                     to_text(r.cycle).c_str(), exact(o.cycle_step).c_str(), exact(o.criterion.settle).c_str(), r.cycle.trials);
}

std::string to_text(const KcProgress& p, const KcOptions& o) {
    const std::string totals = strprintf("; %lld trials, %s s simulated", p.trials, exact(std::round(p.simulated)).c_str());
    const std::string of = strprintf("%zu of %zu case%s", p.searching, p.cases, p.cases == 1 ? "" : "s");
    const auto bracket = [&] {
        return p.searching == 0 ? std::string("all brackets within tol ") + exact(o.tol) + " N"
                                : of + " narrowing, widest bracket " + bracket_number(p.widest, p.widest, 1) + " N (tol " + exact(o.tol) + " N)";
    };
    switch (p.phase) {
        case KcProgress::Phase::start:
            return strprintf("k_c(start), round %d: ", p.round) + bracket() + totals;
        case KcProgress::Phase::continuation:
            return strprintf("k_c(cycle), continuation step %d: ", p.round) + of + " descending, at k = " +
                   bracket_number(p.k, o.cycle_step, 1) + " N" + totals;
        case KcProgress::Phase::cycle:
            return strprintf("k_c(cycle), round %d: ", p.round) + bracket() + totals;
    }
    return totals;
}

std::string tsv_columns(const KcResult& r) {
    const double ws = width(r.start), wc = width(r.cycle);
    return bracket_number(r.start.below, ws, 2) + "\t" + bracket_number(r.start.above, ws, 2) + "\t" +
           bracket_number(r.cycle.below, wc, 2) + "\t" + bracket_number(r.cycle.above, wc, 2) + "\t" +
           std::to_string(r.start.trials) + "\t" + std::to_string(r.cycle.trials);
}

}  // namespace snake
