// The early stop of a sweep's runs (the parameter early_stop, on by default in sweeps): a
// run ends before its duration once it has provably settled, at rest or in a steady regular
// motion, and is measured on its settled end.
//
// The rule, for a run in an arena without walls, boxes or ramps (where the train is matters
// there: it may meet one later; such runs run their full length). W = duration - transient is
// the statistics window the config asked for; the confirmation block is L = max(W / 6, 10 s)
// with at least 256 samples, and the run is checked every L / 4 of simulated time, from
// max(4L, transient / 2) on. At a check at time t, the four blocks [t - 4L, t - 3L], ...,
// [t - L, t] and their union must
//   1. carry one motion label (classify_robot_motion, from the values as the file keeps them),
//      and that label is a regular one: stationary, oscillating, straight or meandering
//      (never irregular or chaotic: those run their full length);
//   2. agree in what the run's statistics measure: mean omega, mean |omega|, the planar speed
//      and the net speed (|mean velocity|) of the centre of mass, and on a slope also the
//      velocity up the slope and along x and y (on flat ground every heading is the same
//      physics: a train that turns has settled as well as one that does not), each a
//      Hann-weighted mean over the block (a taper: a block's share of a period of the swing or
//      of the forth and back is not read as a change). Any two blocks within `tolerance`
//      (0.25 %) of the union's value, against a floor for values near zero (0.5 rad/s, the
//      stationary threshold, for wheel rates; 1 cm/s for velocities);
//   3. for meandering, agree in the swing's frequency within one frequency bin of a block (1/L).
// Then the run ends at t, its statistics (and so its label, which `classify` computes from
// t >= stats.from) over the union [t - 4L, t]; stop_reason says "settled: <label>". A run
// whose blocks never agree runs to its duration.
//
// Why four blocks, 0.25 % and not before half the transient: the 5-car train has plateaus
// that hold within 0.5 % for 60-100 s and then move on (another meandering state, or from
// straight to meandering). Three blocks at 0.5 % stopped 5 of the phase-diagram example's 56
// runs on such a plateau (statistics 1-37 % off the full-length run's, one label wrong); this
// rule stops none of them (docs/validation/early_stop.md, made by
// scripts/early_stop_validation.py, with the labels and statistics against full-length runs;
// the direction-dependent statistics mean_v_forward, v_slope and displacement of a turning
// train on flat ground depend on where it points at the end and on the window's length).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "sweeps/studies/robot_labels.hpp"
#include "engine/simulation.hpp"

namespace snake {

struct EarlyStopRule {
    double block = 0;          ///< s, length L of each confirmation block (0: no early stop)
    int blocks = 4;            ///< blocks that must agree
    double tolerance = 0.0025; ///< relative agreement of each statistic between blocks
    double earliest = 0;       ///< s, no stop before this (half the transient)
    double omega_floor = 0.5;  ///< rad/s, scale of a wheel-rate statistic near zero (the stationary threshold)
    double speed_floor = 0.01; ///< m/s, scale of a velocity statistic near zero
    double check_every = 0;    ///< s of simulated time between checks
    /// Flat ground: every heading is the same physics, so the direction of the motion is not
    /// compared (a turning train is as settled as a straight one); on a slope it is.
    bool heading_free = true;
};

/// s: the shortest confirmation block.
inline constexpr double kMinSettleBlock = 10.0;
/// The fewest samples a confirmation block must hold.
inline constexpr double kMinSettleSamples = 256;

/// The rule for a run of `spec` (block 0 where early_stop is off or the run is too short for
/// its blocks to end before its duration).
EarlyStopRule early_stop_rule(const SimSpec& spec);

/// The settle check at the record's last sample.
SettleVerdict settle_check(const RunRecord& so_far, const EarlyStopRule& rule, const cls::RobotThresholds& th = {});

/// Simulation::run's control for a run of `spec`: the rule's checks, or none.
RunControl early_stop_control(const SimSpec& spec);

}  // namespace snake
