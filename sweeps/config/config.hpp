// Sweep configs: fixed parameters, swept axes, zip groups; the runs are the cartesian
// product of the axes in file order, the last axis varying fastest. This file is the grid;
// sweeps/config/config_toml.hpp reads it from TOML:
//
//   name = "paper modes"                 # optional
//   [fixed]                              # any parameter of engine/parameters.cpp
//   cars = 5
//   duration = 300                       # sweep default 300 s; transient default_transient(duration)
//   car_k = [2, 2, 0.3, 2, 2]            # optional per-car lists: car_<field> of any car field
//   [vary]
//   k = [0.5, 1, 5]                      # a list
//   a = {from = 0.5, to = 2, step = 0.5} # a range by step (endpoint included within 1e-9 steps)
//   slope = {from = -0.2, to = 0.2, num = 9}
//   tau = {from = 0.01, to = 1, num = 5, log = true}
//   reverse = [false, true]
//   [[zip]]                              # values that vary together: one axis
//   a = [0.5, 1, 1]
//   k = [0.5, 1, 5]
//   [[walls]]                            # x, y, length, angle, thickness, height
//   x = 3.0
//   length = 8
//   angle = 1.5708
//   [[boxes]]                            # x, y, angle, size_x, size_y, size_z, mass
//
// Errors name the file, the line, the key and what was expected (ConfigError).
//
// Errors: ConfigError (below) for a config that cannot be read or is wrong (file:line:key:
// what was expected), thrown by config_toml.hpp's readers; run_spec() and swept_values() take
// an id below run_count() (they do not check it) and throw nothing but std::bad_alloc.
#pragma once

#include "engine/robot_spec.hpp"
#include "sweeps/config/record_datasets.hpp"
#include "sweeps/studies/continuation.hpp"
#include "sweeps/studies/model_chaos.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One dimension of the grid: one parameter, or a zip group of several of equal length.
struct Axis {
    std::vector<std::string> names;
    std::vector<std::vector<double>> values;  ///< values[p][i]: parameter p at index i
    int line = 0;
    std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

/// Which runs of a sweep get the model tests ([classify] model_tests).
enum class ModelTests { off, residual, all };
/// "off", "residual", "all".
const char* to_string(ModelTests m);
/// The mode spelled `word`; false (and `m` untouched) if it is none.
bool model_tests_from_string(const std::string& word, ModelTests& m);

/// s: the model exponent's span for a residual run (from the run's end; at most the run's
/// statistics window). An e-fold in 10 s (ModelChaosOptions::positive) shows 10 times over it.
inline constexpr double kResidualModelSpan = 100;

struct SweepConfig {
    std::string path;
    std::string text;               ///< the file as read
    std::string name;
    std::string preset = "default"; ///< the preset applied first (the config's key or --preset; its own name, not an older one)
    SimSpec base;                   ///< defaults + [fixed] (+ per-car lists, walls, boxes)
    std::vector<Axis> axes;         ///< in file order
    bool transient_given = false;   ///< fixed or swept; else each run's is default_transient(duration)
    std::vector<std::string> warnings;
    std::uint64_t hash = 0;         ///< of the resolved config (base spec + axes), not of the text
    /// A [continuation] table: the config is then run by `snakesweep continuation CONFIG`
    /// (each run of the grid is one case that the continuation ramps), not by `run`.
    bool has_continuation = false;
    ContinuationSpec continuation;
    /// [classify] model_tests: which runs get the model-based chaos tests
    /// (sweeps/studies/model_chaos.hpp; stored as model_* attributes, used by the labels).
    /// "residual" (the default): every run whose motion is in the residual class
    /// (robot_labels.hpp: not stationary, oscillating, straight or meandering), the exponent
    /// from the run's end over kResidualModelSpan (the cross-distance test only with
    /// cross_distance = true); "all" (or true): every run, from the start as `simulate
    /// --model-tests` (with the cross-distance test unless cross_distance = false); "off" (or false).
    ModelTests model_tests = ModelTests::residual;
    ModelChaosOptions model_options = residual_defaults();
    /// The model options' defaults of a sweep whose [classify] table does not set them: no
    /// cross-distance test (model_tests = "all" turns it on unless cross_distance = false).
    static ModelChaosOptions residual_defaults() {
        ModelChaosOptions o;
        o.cross_distance = false;
        return o;
    }
    /// [classify] multivariate = true: `run` labels every moving run also from all wheel speeds
    /// and joint yaws together (mv_* columns, as `classify --multivariate`). Labels only: not
    /// part of the config hash (labels can be redone at any time).
    bool multivariate_labels = false;
    /// record = [...]: the datasets each run of the sweep keeps in its group (names of
    /// record_dataset_names(), in that order); t, omega and joint_yaw always (the labels are
    /// made from them). Default: default_record() (what the labels, the report and the plots read).
    std::vector<std::string> record = default_record();
    /// [adaptive] levels = L (> 0): an adaptive phase diagram over the two axes, starting on
    /// every 2^L-th value (sweeps/run/adaptive.hpp); 0: the full grid.
    int adaptive_levels = 0;

    std::size_t run_count() const;
    /// Names of every swept parameter, axis by axis.
    std::vector<std::string> swept() const;
    /// The value of every swept parameter in run `id` (same order as swept()).
    std::vector<double> swept_values(std::size_t id) const;
    SimSpec run_spec(std::size_t id) const;
    std::string hash_hex() const;
};

/// Hash of the resolved config (every base parameter, per-car lists, walls, boxes, axes).
std::uint64_t config_hash(const SweepConfig& c);

/// Values of a range, exactly as the config would expand it (for tests and docs).
std::vector<double> expand_step(double from, double to, double step);
std::vector<double> expand_num(double from, double to, std::int64_t num, bool log);

/// The sweep default duration, which respects the long transients (docs/model.md).
constexpr double kSweepDuration = 300.0;
/// At most this many values on one axis, and this many runs in a grid (refused at once,
/// before anything is expanded); more than kManyRuns (sweeps/cli) needs --yes.
constexpr std::size_t kMaxAxisValues = 1000000;
constexpr std::size_t kMaxRuns = 1000000000000ULL;
/// Warn when the statistics window or the discarded transient is shorter than these.
constexpr double kMinTransient = 150.0;
constexpr double kMinWindow = 50.0;

}  // namespace snake
