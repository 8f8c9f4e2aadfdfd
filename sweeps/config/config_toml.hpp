// Reads a sweep config from TOML (the format of sweeps/config/config.hpp, keys in docs/config.md)
// and checks it: every key known, every value in range, per-car lists of the right length,
// no field given two ways (fixed and swept, per car and fixed or swept), every run valid.
//
// Errors: ConfigError (config.hpp) for every problem of a config: the file, the line, the key
// and what was expected; a text over the TOML limits (toml_limits.hpp) likewise.
#pragma once

#include "sweeps/config/config.hpp"
#include "sweeps/config/sweep_size.hpp"

#include <string>

namespace snake {

/// Reads and checks a config. Throws ConfigError ("FILE:LINE: key 'k': expected ...").
/// `preset` (the command line's --preset, "" for none) is applied first, as a `preset` key
/// would be; a config that names a preset too is refused. A grid whose shard has more runs
/// than `limit` allows is refused from the axes' sizes, before a run is expanded or checked
/// (the message gives the count, an estimate of the cost and limit.raise_hint).
/// A config file's text: a regular file of at most kMaxConfigBytes (else ConfigError).
std::string read_config_text(const std::string& path);
SweepConfig load_config(const std::string& path, const std::string& preset = "", const RunLimit& limit = {});
SweepConfig parse_config(const std::string& text, const std::string& path, const std::string& preset = "",
                         const RunLimit& limit = {});

}  // namespace snake
