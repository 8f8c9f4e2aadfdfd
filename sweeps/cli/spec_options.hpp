// Command-line flags for every parameter of a SimSpec, generated from the tables of
// engine/parameters.hpp: --name VALUE with units, default and allowed range in --help;
// --car-<field> V0,V1,... for every car field; --wall and --box in their tables' order.
#pragma once

#include "engine/parameters.hpp"
#include "engine/robot_spec.hpp"

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

namespace snake {

struct SpecOptions {
    std::string preset;                                       ///< --preset NAME ("": none), applied first
    std::map<std::string, double> values;                    ///< parameter name -> value given
    std::map<std::string, std::vector<double>> car_lists;    ///< car field -> --car-<field> values
    std::vector<std::string> walls;                          ///< --wall texts
    std::vector<std::string> boxes;                          ///< --box texts
    std::vector<std::string> ramps;                          ///< --ramp texts
};

/// Checks a --preset option's value against the presets (engine/parameters.hpp); returns it.
CLI::Option* add_preset_check(CLI::Option* option);

/// Adds the flags to `app`; their values land in `opts` when parsed.
void add_spec_options(CLI::App& app, SpecOptions& opts);

/// Applies the parsed flags to `spec`. Throws CLI::ValidationError naming the flag on a
/// bad value (a malformed --wall, a per-car list of the wrong length, a field given both
/// for every car and per car, an invalid spec).
void apply_spec_options(const SpecOptions& opts, SimSpec& spec);

/// --vary NAME=V1,V2,...: the parameter and its values, each checked against the parameter's
/// range. `searched`: the parameter the command changes itself (refused). Throws
/// CLI::ValidationError.
std::pair<const ParamInfo*, std::vector<double>> parse_vary(const std::string& text, const std::string& searched);

/// The cases of a command with --vary: `base` once if `vary` is "", else one copy of it per
/// value (the varied parameter and its values kept). Throws CLI::ValidationError.
struct VariedCases {
    std::vector<SimSpec> specs;
    const ParamInfo* parameter = nullptr;  ///< nullptr without --vary
    std::vector<double> values;
    /// The column name and the value of case i in tables ("case" and "0" without --vary).
    std::string name() const { return parameter ? parameter->name : "case"; }
    std::string value_text(std::size_t i) const;
};
VariedCases varied_cases(const SimSpec& base, const std::string& vary, const std::string& searched);

/// "--wheel-friction" for "wheel_friction".
std::string flag_name(const std::string& parameter);

}  // namespace snake
