// Adiabatic continuation: one parameter of a running train ramped slowly, the state carried
// from each value to the next (no restart), the steady motion measured at each value; there
// and back, to show first-order transitions and their hysteresis (the paper's velocity
// profile on slopes: a = 1, k = 2.0, 1.2, 0.2).
//
// Errors: run_continuations throws InvalidSpec for a spec or a ramp that does not validate
// (ContinuationSpec::validate, SimSpec::validate, car_k or car_a lists); a case that
// diverges is marked in its points, not thrown.
#pragma once

#include "engine/robot_spec.hpp"
#include "engine/run_record.hpp"

#include <string>
#include <vector>

namespace snake {

struct ContinuationSpec {
    std::string parameter = "slope";  ///< what changes while the train runs: slope, k or a
    double start = 0, stop = 0.1, step = 0.01;  ///< the values: start, start +- step, ..., stop
    bool there_and_back = true;       ///< then back from stop to start
    double warmup = 120;              ///< s at the first value, from rest
    double settle = 60;               ///< s at each later value
    double window = 20;               ///< s at the end of each value that is averaged
    double record = 0;                ///< s kept at the last value after the ramp, recorded as a run (0: none)

    /// Every rule a continuation obeys, once for the command line and the config: each
    /// problem with the field it concerns ("parameter", "values", "step", "window", ...).
    std::vector<SpecError> validate() const;
};

/// The recorded end of one continuation (ContinuationSpec::record > 0): the spec at the ramp's
/// last value, its duration the whole continuation and its transient the ramp (so the run's
/// statistics cover the recorded stretch), and the record of that stretch.
struct ContinuationRun {
    SimSpec spec;
    RunRecord record;
};

/// The steady motion at one value of the ramp (means over the window).
struct ContinuationPoint {
    double value = 0;
    int leg = 0;                 ///< 0 on the way out, 1 on the way back
    double time = 0;             ///< s, simulated time at the end of the window
    double mean_abs_omega = 0;   ///< rad/s, all wheels
    double v_slope = 0;          ///< m/s, centre of mass velocity up the slope (+x)
    double speed = 0;            ///< m/s, planar speed of the centre of mass
    bool diverged = false;
};

/// {"value": ..., "leg": "out" | "back", "time": ..., "mean_abs_omega": ..., "v_slope": ...,
/// "speed": ..., "diverged": ...}
std::string to_json(const ContinuationPoint& p);
/// The point as TSV columns: value, leg, time, mean_abs_omega, v_slope, speed, diverged (0/1).
std::string tsv_columns(const ContinuationPoint& p);
/// One aligned text line, below the header of continuation_text_header(parameter).
std::string to_text(const ContinuationPoint& p);
std::string continuation_text_header(const std::string& parameter);
/// The ramp as the flags that give it ("--parameter slope --from 0 ... [--one-way]").
std::string ramp_flags(const ContinuationSpec& c);

/// The values of the ramp, in order (start..stop, then back without repeating stop).
std::vector<std::pair<double, int>> continuation_values(const ContinuationSpec& c);

/// One continuation per case (cases in parallel; results independent of threads). With
/// c.record > 0 and `runs`, also the recorded end of each (one per case, in order). Throws
/// InvalidSpec for a bad spec or parameter.
std::vector<std::vector<ContinuationPoint>> run_continuations(const std::vector<SimSpec>& cases,
                                                              const ContinuationSpec& c, int threads = 0,
                                                              std::vector<ContinuationRun>* runs = nullptr);

}  // namespace snake
