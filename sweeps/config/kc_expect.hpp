// An expectations file of `snakesweep kc --check` (docs/kc.md, "k_c as a regression test"):
// one [[case]] table per case, each with
//   name = "5 cars, a = 1"                   required, unique
//   preset = "reference"                     optional, applied first (engine/parameters.hpp)
//   cars = 5, a = 1, slope = 0.02, ...       any key of the parameter table but k (what kc
//   car_body_mass = [1, 1, 2]                searches), duration, transient, early_stop (a
//                                            trial's length is kc's); per-car lists
//   tol, k_lo, k_hi, step, trial, settle,    kc's options (`kc --help`; N and s), their
//   window, moving_omega, horizon, hold      defaults where not given
//   start = [0.33, 0.35]                     what must hold, in N: k_c(start) (and/or cycle,
//   cycle = {value = 0.106, rel = 0.03}      k_c(cycle)) lies in [lo, hi], or within rel
//                                            (a fraction) of value; at least one of the two
// A case without `cycle` runs no continuation.
//
// Errors: ConfigError naming the file, the line, the key and what was expected (unknown keys
// with a did-you-mean, values out of range, a case the engine would refuse).
#pragma once

#include "engine/robot_spec.hpp"
#include "sweeps/studies/critical_k.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snake {

/// N: where a critical value must lie, [lo, hi].
struct KcInterval {
    double lo = 0, hi = 0;
    std::string text() const;  ///< "[0.33, 0.35] N"
};

struct KcExpectCase {
    std::string name;
    int line = 0;                     ///< of its [[case]] header
    SimSpec spec;                     ///< defaults, its preset, its keys (k unused)
    std::string preset = "default";
    std::vector<std::pair<std::string, double>> keys;  ///< the parameter keys as given, in file order
    KcOptions options;                ///< its kc options (cycle: only with a cycle expectation)
    std::optional<KcInterval> start, cycle;
    /// FNV-1a of the resolved case: every parameter of its spec, its per-car lists, its
    /// options and expectations (the JUnit report's config hash), 16 hex digits.
    std::string hash_hex() const;
};

/// Reads and checks an expectations file (at most kMaxConfigBytes, the TOML limits of a config).
std::vector<KcExpectCase> load_kc_expectations(const std::string& path);
std::vector<KcExpectCase> parse_kc_expectations(const std::string& text, const std::string& path);

/// The option keys of a case, in the order `--write-expect` writes them.
const std::vector<std::string>& kc_option_keys();

}  // namespace snake
