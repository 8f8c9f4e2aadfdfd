// The largest Lyapunov exponent from the equations (Benettin et al. 1980): a twin d0 away
// from the reference, both advanced by T, the distance's growth logged and the twin put back
// d0 away along the grown difference; the exponent is the mean log growth per unit time.
//
// Errors: throws nothing of its own (std::bad_alloc aside); what the TwinSystem throws
// passes through (the robot's twin: InvalidSpec for a bad spec). A system that fails during the
// estimate gives healthy = false.
#pragma once

#include "classify/model_tests/twin_system.hpp"

#include <string>
#include <vector>

namespace snake {

struct BenettinOptions {
    double transient = 0;        ///< time the reference runs first (onto the attractor)
    /// Intervals renormalized but not counted: the twin's direction turns towards the most
    /// expanding one first (a random start direction of a constrained system, e.g. a joint
    /// pulled apart, first snaps back through fast transients).
    int settle = 0;
    double interval = 0.5;       ///< T, time between renormalizations
    int intervals = 400;         ///< number of renormalizations
    double d0 = 1e-8;            ///< the twin's distance after each renormalization
    unsigned long long seed = 1; ///< of the first direction
    int batches = 10;            ///< for the uncertainty (batch means)
    /// converged: |last half - whole| <= abs_tolerance + rel_tolerance |whole|
    double abs_tolerance = 0.02;
    double rel_tolerance = 0.1;
};

struct BenettinResult {
    double exponent = 0;       ///< per unit time (1/s)
    double uncertainty = 0;    ///< standard error from batch means
    double last_half = 0;      ///< the estimate from the second half of the intervals only
    bool converged = false;    ///< last_half agrees with exponent (options' tolerances)
    int intervals = 0;         ///< done (fewer if the system failed)
    double simulated = 0;      ///< time advanced by reference and twin together
    std::vector<double> running;  ///< the running estimate after each interval
    bool healthy = true;
    std::string note;          ///< why it stopped early, if it did
};

BenettinResult largest_lyapunov(TwinSystem& system, const BenettinOptions& options = {});
/// The same with the default options but these three (the form of the reference exponents).
BenettinResult largest_lyapunov(TwinSystem& system, double transient, double interval, int intervals);

}  // namespace snake
