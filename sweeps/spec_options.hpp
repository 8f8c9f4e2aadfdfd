// Command-line flags for every parameter of a SimSpec, generated from the parameter table
// (engine/parameters.hpp): --name VALUE with units, default and allowed range in --help.
#pragma once

#include "engine/robot_spec.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

namespace snake {

struct SpecOptions {
    std::map<std::string, double> values;   ///< parameter name -> value given on the command line
    std::vector<double> car_k;              ///< --car-k: per-car k, one value per car
    std::vector<double> car_wheel_radius;   ///< --car-wheel-radius
    std::vector<std::string> walls;         ///< --wall X,Y,LENGTH,ANGLE[,THICKNESS,HEIGHT]
    std::vector<std::string> boxes;         ///< --box X,Y,ANGLE[,SX,SY,SZ,MASS]
};

/// Adds the flags to `app`; their values land in `opts` when parsed.
void add_spec_options(CLI::App& app, SpecOptions& opts);

/// Applies the parsed flags to `spec`. Throws CLI::ValidationError naming the flag on a
/// bad value (a malformed --wall, a per-car list of the wrong length, an invalid spec).
void apply_spec_options(const SpecOptions& opts, SimSpec& spec);

/// "--wheel-friction" for "wheel_friction".
std::string flag_name(const std::string& parameter);

}  // namespace snake
