// Accurate integration of the isolated wheel: Boost.Odeint's Dormand-Prince 5(4) with
// error control and dense output, and event location on the dense output (Poincare
// sections, phi crossing a value) to ~1e-13 in time.
//
// Errors: pure functions of numbers; they throw nothing.
#pragma once

#include "engine/wheel/model.hpp"

#include <functional>
#include <vector>

namespace snake::wheel {

struct FlowOptions {
    double abs_tol = 1e-11;
    double rel_tol = 1e-11;
    double max_step = 0.02;   ///< time units; keeps events from being stepped over
};

/// Stop where g(s) crosses zero in `direction` (+1: upward, -1: downward, 0: either).
struct Event {
    std::function<double(const State&)> g;
    int direction = +1;
    int skip = 0;             ///< crossings to let pass before stopping
};

struct FlowResult {
    State end;
    double t = 0;             ///< time at the end
    bool hit = false;         ///< stopped at the event
    bool stopped = false;     ///< stopped by the `stop` predicate
};

/// Integrates from s0 for at most t_max. Stops at the event (if given), or when
/// stop(t, s) returns true after a step (if given). If `samples` is given, it receives the
/// state every sample_dt (dense output) including the start.
FlowResult integrate(const Params& p, const State& s0, double t_max, const Event* event = nullptr,
                     const std::function<bool(double, const State&)>& stop = {}, double sample_dt = 0,
                     std::vector<State>* samples = nullptr, const FlowOptions& opt = {});

}  // namespace snake::wheel
