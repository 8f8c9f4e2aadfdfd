// Labels every run of a sweep file (stationary, oscillating, straight, meandering, chaotic,
// diverged, error) from the omega of all wheels after each run's transient and the last
// joint's yaw, and writes the label and evidence columns (sweep_file.hpp's label_columns())
// into /summary. Re-runnable: earlier label columns are replaced.
#pragma once

#include "classify/robot_labels.hpp"

#include <cstddef>
#include <string>

namespace snake {

/// Returns the number of runs labelled; throws out::H5Error.
std::size_t label_sweep_file(const std::string& path);
std::size_t label_sweep_file(const std::string& path, const cls::RobotThresholds& thresholds);

}  // namespace snake
