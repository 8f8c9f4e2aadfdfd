// The isolated wheel's results as `snakesweep wheel` prints them: aligned text lines (the
// CSV of a diagram and a portrait: diagram.hpp).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "engine/wheel/diagram.hpp"
#include "engine/wheel/fixpoints.hpp"

#include <string>
#include <vector>

namespace snake::wheel {

/// "# isolated wheel: a = ..., tau = ..., I = ..., f = ...  (the equations)"
std::string params_text(const Params& p);
/// The fixpoints at p.k: a header and one line each (phi, x, type, eigenvalues).
std::string fixpoints_text(const Params& p, const std::vector<Fixpoint>& fixpoints);
/// One line: kind, k, period, mean omega, ranges, Floquet multipliers, stability.
std::string to_text(const Cycle& c);
/// The critical values of a diagram (pitchfork, HB, the connections, SNC) and its branches.
std::string to_text(const Diagram& d, const Params& p);

}  // namespace snake::wheel
