// Where a step's time goes, by Bullet's own profile zones (BT_PROFILE: "solveConstraints",
// "solveGroupCacheFriendlyIterations", "performDiscreteCollisionDetection", ...), for the
// benchmarks (bench/bench_engine.cpp, docs/validation/benchmarks.md). Off by default: every zone then
// costs one relaxed atomic load. Counts the calling thread's zones only.
//
// Errors: throws what Simulation throws (InvalidSpec for a bad spec).
#pragma once

#include <string>
#include <vector>

namespace snake {

struct StageTime {
    std::string zone;   ///< Bullet's zone name, with its parents: "stepSimulation/solveConstraints"
    double seconds;     ///< wall time inside the zone, its children included
    long long calls;
};

/// Starts (or stops) timing the zones, from zero.
void enable_stage_profile(bool on);
/// The zones timed since enable_stage_profile(true), in the order they were first entered.
std::vector<StageTime> stage_profile();

}  // namespace snake
