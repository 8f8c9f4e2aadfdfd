// The critical rod constant k_c of a train: where locomotion sets in (paper, Sec. "critical
// k"). Two values, each bracketed to a tolerance:
//   k_c(start): the smallest k at which the train, started from the spec's initial condition
//               (at rest), moves and keeps moving: bisection over independent runs;
//   k_c(cycle): the smallest k at which the locomotive limit cycle exists: from a moving
//               state the train keeps its state while k is lowered step by step (adiabatic
//               continuation); the last interval is then bisected from the restored state.
// k_c(cycle) <= k_c(start) where the rest state and the limit cycle coexist (hysteresis).
//
// "Moving" is the criterion: mean |omega| of all wheels over the last `window` seconds of a
// trial above `moving_omega`, and not dying away, judged by the question asked:
// - a start trial (k_c(start)): extrapolated at the rate it changed from the window before
//   (geometrically, per window; growth counts as no change), mean |omega| is still above
//   `moving_omega` `horizon` seconds after the trial. A train whose drive is too weak
//   coasts to rest (time constant about 13 s without drive: a fifth per 20 s window) and
//   fails; one that started fast and settles onto a slower limit cycle (it loses a tenth a
//   window: 5 cars, a = 0.75, k = 2) passes;
// - a continuation step (k_c(cycle)): at least `hold` of its mean over the window before. Just
//   below k_c(cycle) the decay is very slow (one car at k = 0.1, just below its k_c(cycle),
//   rolls for ~1000 s before it stops), slow enough to pass the trend test: only a speed that
//   holds over whole windows counts as a limit cycle; a longer settle checks it.
// Results do not depend on the number of threads: every round evaluates the same points (a
// fixed three per interval), in parallel across cases and points.
//
// Errors: find_kc throws InvalidSpec for options that do not validate (KcOptions::validate)
// or a case that does not (SimSpec::validate, car_k or car_a lists); a value not found is a
// bracket with its note, not an error.
#pragma once

#include "engine/robot_spec.hpp"

#include <functional>
#include <string>
#include <vector>

namespace snake {

class JsonObject;  // base/json.hpp

struct KcCriterion {
    double trial = 120;         ///< s, length of a start trial (from rest)
    double settle = 60;         ///< s at each k of the continuation (and of its bisection trials)
    double window = 20;         ///< s, the end of a trial over which mean |omega| is taken
    double moving_omega = 2.0;  ///< rad/s; mean |omega| above this: moving
    double horizon = 60;        ///< s; start trials: ... and still above it this long after, at its trend
    double hold = 0.9;          ///< continuation: ... and at least this share of the window before
};

/// Mean |omega| of all wheels over the last two windows of a stretch of simulation.
struct OmegaWindows {
    double previous = 0, last = 0;  ///< rad/s; NaN if the run diverged
    /// mean |omega| `ahead` s after the last window, extrapolated at the trend of the two
    /// windows (geometric per `window` s; a rising trend counts as flat)
    double extrapolated(double ahead, double window) const;
    /// a start trial: the train started and is not coasting to rest
    bool started(const KcCriterion& c) const {
        return last > c.moving_omega && extrapolated(c.horizon, c.window) > c.moving_omega;
    }
    /// a continuation step: the train holds a limit cycle
    bool holds(const KcCriterion& c) const { return last > c.moving_omega && last >= c.hold * previous; }
};

/// The most bisection steps a bracket may take (tol >= (k_hi - k_lo) / 2^kMaxBisections).
inline constexpr int kMaxBisections = 40;
/// The most steps of the continuation down in k (cycle_step >= (k_hi - k_lo) / kMaxCycleSteps).
inline constexpr double kMaxCycleSteps = 100000;
/// s: the longest trial, settle, window or horizon (the parameter table's longest duration).
inline constexpr double kMaxTrialSeconds = 1e7;

struct KcOptions {
    double k_lo = 0.0;          ///< N, the search interval
    double k_hi = 2.0;
    double tol = 0.005;         ///< N, width of the final brackets
    double cycle_step = 0.02;   ///< N, the continuation's step down in k
    bool cycle = true;          ///< also k_c(cycle) (the continuation)
    int threads = 0;            ///< 0: all cores
    KcCriterion criterion;

    /// Every rule the options obey: each problem with the option it concerns ("k_lo", "tol",
    /// "window", ...). find_kc refuses options with problems (InvalidSpec).
    std::vector<SpecError> validate() const;
};

/// One critical value: k_c in (below, above]; NaN bounds when not found (see note).
struct KcBracket {
    double below = 0, above = 0;
    int trials = 0;              ///< simulations (or continuation steps) it took
    double simulated = 0;        ///< s of simulated time it took
    std::string note;            ///< why it was not found ("" when found)
    bool found() const { return note.empty(); }
    double value() const { return 0.5 * (below + above); }
};

struct KcResult {
    KcBracket start, cycle;
};

/// Mean |omega| over all wheels of a running simulation during the last two windows of the
/// next `seconds` (sampled every 10 ms). Advances the simulation by `seconds` (>= 2 windows).
OmegaWindows mean_abs_omega_ahead(class Simulation& sim, double seconds, double window);

/// Where a search stands, after each of its steps (for progress on standard error).
struct KcProgress {
    enum class Phase { start, continuation, cycle } phase = Phase::start;
    int round = 0;                ///< bisection round (start, cycle) from 1; continuation steps taken
    std::size_t searching = 0;    ///< cases still being narrowed (continuation: still descending)
    std::size_t cases = 0;        ///< all cases
    double widest = 0;            ///< N, the widest bracket still being narrowed (NaN: none yet)
    double k = 0;                 ///< N, continuation: the lowest k at which a case still moves
    long long trials = 0;         ///< simulations (or continuation steps) so far, all cases
    double simulated = 0;         ///< s of simulated time so far, all cases
};
/// Called on the calling thread of find_kc (never from two threads at once).
using KcProgressCallback = std::function<void(const KcProgress&)>;

/// k_c of each case (the spec's k is ignored; its a, cars, slope, ... are used). Cases and
/// trials run in parallel. Throws InvalidSpec for a bad case or options. `progress`, if
/// given, is told after every bisection round and every continuation step.
std::vector<KcResult> find_kc(const std::vector<SimSpec>& cases, const KcOptions& options,
                              const KcProgressCallback& progress = {});

/// One line for a progress report: "k_c(start), round 3: 2 of 2 cases narrowing, widest
/// bracket 0.0625 N (tol 0.005 N); 14 trials, 1680 s simulated".
std::string to_text(const KcProgress& p, const KcOptions& o);

/// {"value": ..., "below": ..., "above": ..., "trials": ..., "simulated_s": ..., "note": ...}
/// (value null and the note when not found).
std::string to_json(const KcBracket& b);
/// "0.5512 in (0.55, 0.5525]" or "not found: NOTE".
std::string to_text(const KcBracket& b);
/// The criterion and the search's steps as one JSON object ("criterion" of `kc --json`).
std::string criterion_json(const KcOptions& o);
/// Adds the unit of every number of a bracket (to_json) and of the criterion to `u`, by key
/// ("units" of `kc --json`; "1": a pure number).
void add_kc_units(JsonObject& u);
/// The criterion in one sentence ("moving: mean |omega| of all wheels over the last 10 s ...").
std::string criterion_text(const KcOptions& o);
/// The two lines of a case in text: k_c(start) and k_c(cycle) with how they were found.
std::string to_text(const KcResult& r, const KcOptions& o);
/// A TSV row (after the case's value): start_below, start_above, cycle_below, cycle_above,
/// start_trials, cycle_trials (null where not found).
std::string tsv_columns(const KcResult& r);

}  // namespace snake
