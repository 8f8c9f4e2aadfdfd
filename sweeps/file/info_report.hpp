// What `snakesweep info` prints of a sweep file (read_sweep_info, sweep_file.hpp): text, whose
// names and config from the file are terminal-safe (a crafted name cannot send escape
// sequences), and one JSON object.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "sweeps/file/sweep_file.hpp"

#include <string>

namespace snake {

/// `path`: the file as the user named it; `with_config`: the config text too.
std::string to_text(const SweepInfo& info, const std::string& path, bool with_config);
std::string to_json(const SweepInfo& info, const std::string& path, bool with_config);

}  // namespace snake
