// The cross-distance test of Wernecke, Sandor and Gros ("How to test for partially
// predictable chaos", Sci. Rep. 7:1087, 2017), on a TwinSystem.
//
// Pairs of states start on the attractor: the reference at points `spacing` apart along its
// trajectory, the twin displaced from it by delta in a fixed random direction, for several
// decades of delta. After a horizon T both are compared through the system's bounded
// observable:
//   D(delta) = < |o_twin(T) - o_ref(T)| >  over the pairs: the cross-distance;
//   nu       = d log D / d log delta      (least squares over the deltas);
//   C        = ensemble cross-correlation of o_twin(T) and o_ref(T) over the pairs at the
//              smallest delta, averaged over the observable's coordinates.
// Regular (laminar) motion keeps the distance proportional to delta: nu ~ 1. Chaos forgets
// delta once the distance has grown to the attractor's scale: nu ~ 0. Chaotic pairs that
// stay correlated (C well above 0) are partially predictable, else strongly chaotic.
// The horizon must exceed the time the smallest delta needs to grow, ~ ln(1/delta)/lambda:
// horizon_for() derives it from the largest Lyapunov exponent.
//
// Errors: throws nothing of its own (std::bad_alloc aside); what the TwinSystem throws passes
// through. A system that fails gives healthy = false.
#pragma once

#include "classify/model_tests/twin_system.hpp"

#include <string>
#include <vector>

namespace snake {

struct CrossDistanceOptions {
    std::vector<double> deltas = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
    int pairs = 24;               ///< starting points on the attractor
    double spacing = 1.0;         ///< time between starting points
    double transient = 0;         ///< time the reference runs first (onto the attractor)
    double horizon = 20;          ///< T, time each pair is evolved
    unsigned long long seed = 2;  ///< of the displacement direction
    double nu_threshold = 0.5;    ///< nu below: chaos
    double c_threshold = 0.5;     ///< C at or above (chaos): partially predictable
};

struct CrossDistanceResult {
    std::vector<double> deltas;
    std::vector<double> distance;  ///< D(delta)
    double nu = 0;
    double correlation = 0;        ///< C at the smallest delta
    double horizon = 0;
    int pairs = 0;
    double simulated = 0;          ///< time advanced by references and twins together
    bool healthy = true;
    std::string label;             ///< "regular", "partially_predictable", "strongly_chaotic"
    std::string note;
};

CrossDistanceResult cross_distance_test(TwinSystem& system, const CrossDistanceOptions& options = {});

/// A horizon long enough for the smallest delta to grow to order one at exponent lambda
/// (2 ln(1/delta_min) / lambda), within [shortest, longest]; longest if lambda <= 0.
double horizon_for(double lambda, double delta_min, double shortest, double longest);

}  // namespace snake
