// Chaos from the model itself, for one run: the largest Lyapunov exponent of the equations
// (classify/model_tests/benettin.hpp) and the cross-distance test (classify/model_tests/cross_distance.hpp) on the
// Bullet robot (sweeps/studies/robot_twin.hpp). `snakesweep simulate --model-tests` and the sweep
// option `[classify] model_tests = true` run it.
//
// Timeline: the reference runs the spec's transient; the exponent is estimated over the
// spec's statistics window (duration - transient, renormalized every `interval`); the
// cross-distance pairs then start from where the reference is, `spacing` apart, each
// evolved over a horizon set by the exponent (horizon_for: 2 ln(1/delta_min)/lambda, within
// [min_horizon, max_horizon]).
//
// Errors: model_chaos_tests throws InvalidSpec for options that do not validate
// (ModelChaosOptions::validate) or a bad spec; a system that fails is the verdict
// `undetermined`, not an error.
#pragma once

#include "classify/model_tests/benettin.hpp"
#include "classify/model_tests/cross_distance.hpp"
#include "engine/robot_spec.hpp"
#include "engine/simulation_state.hpp"
#include "output/run_data.hpp"

#include <string>
#include <vector>

namespace snake {

struct ModelChaosOptions {
    double interval = 0.5;     ///< s, Benettin's renormalization time
    double d0 = 1e-8;          ///< the twin's distance (robot_twin.hpp norm)
    double span = 0;           ///< s, time of the exponent's estimate; 0: the statistics window
    double settle = 2;         ///< s, renormalized but not counted (benettin.hpp), before the span
    bool cross_distance = true;
    std::vector<double> deltas = {1e-8, 1e-6, 1e-4};
    int pairs = 10;
    double spacing = 5;        ///< s
    double min_horizon = 5;    ///< s
    double max_horizon = 20;   ///< s
    /// The exponent counts as positive above this (1/s) and above twice its uncertainty.
    /// Slower growth (an e-fold in more than 10 s) is not told apart, within a run of a few
    /// hundred seconds, from the ln(t)/t drift of neutral directions (docs/classify.md).
    double positive = 0.1;

    /// Every rule the options obey (the config's [classify] and `simulate --model-*` alike):
    /// each problem with the option it concerns ("interval", "pairs", "max_horizon", ...).
    std::vector<SpecError> validate() const;
};

/// The model exponent's verdict: chaotic if the exponent is positive (above
/// ModelChaosOptions::positive and twice its uncertainty), regular if not, undetermined if the
/// system failed. Spelled "chaotic", "regular", "undetermined" (the run's attribute
/// model_exponent_verdict).
enum class ModelVerdict { chaotic, regular, undetermined };
const char* to_string(ModelVerdict v);
/// The verdict spelled `word`; false (and `v` untouched) if it is none.
bool model_verdict_from_string(const std::string& word, ModelVerdict& v);

struct ModelChaosResult {
    BenettinResult lyapunov;
    CrossDistanceResult cross;  ///< empty label if not run
    bool cross_run = false;
    ModelVerdict exponent_verdict = ModelVerdict::undetermined;
    std::string norm;
    double run_seconds = 0;     ///< s, the run's own simulated time (spec duration)
    double simulated = 0;       ///< s, everything the tests simulated (reference and twins)
    double wall_seconds = 0;
};

/// Throws InvalidSpec for options that do not validate(). A max_horizon below min_horizon
/// lowers the shortest horizon to it. `start`: the reference starts from this state (saved
/// from a simulation of `spec`, e.g. the end of the run: already on its attractor) and runs no
/// transient; else from the spec's start through its transient.
ModelChaosResult model_chaos_tests(const SimSpec& spec, const ModelChaosOptions& options = {},
                                   const SimulationState* start = nullptr);

/// At most the seconds model_chaos_tests(spec, options) simulates (the cross-distance test at its
/// longest horizon), for cost estimates.
double model_chaos_simulated(const SimSpec& spec, const ModelChaosOptions& options, bool from_start = true);

/// The result as run-group attributes (model_*) and arrays (model_lyapunov_running,
/// model_cross_distance) of the run's HDF5 group.
void add_model_chaos(const ModelChaosResult& r, out::RunData& run);

/// Text (two-space aligned lines) and JSON (one object) reports.
std::string to_text(const ModelChaosResult& r);
std::string to_json(const ModelChaosResult& r);

}  // namespace snake
