// Labels every run of a sweep file (stationary, oscillating, straight, meandering, chaotic,
// diverged, error) from the omega of all wheels after each run's transient and the last
// joint's yaw, and writes the label and evidence columns (sweep_file.hpp's label_columns())
// into /summary. Re-runnable: earlier label columns are replaced. With `multivariate`, every
// moving run is also labelled from all its wheel speeds and joint yaws together (a mixed
// embedding, classify/labels/multivariate.hpp; columns mv_label, mv_lyapunov, mv_coordinates).
//
// Errors: SweepError and out::H5Error for a file that is not a sweep file or lacks its status
// column; out::H5WriteError / out::IoError for a failed write (the file keeps its last
// commit). A run whose data cannot be labelled gets the label `error` with the reason.
#pragma once

#include "sweeps/studies/robot_labels.hpp"
#include "sweeps/file/sweep_schema.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>
#include <string>

namespace snake {

/// Every run's id and label, as label_sweep_file would write them, without writing anything
/// and without the writer's lock (readable while the sweep runs: its last commit). Runs whose
/// label is in `known` (a run's label depends on its data only) are not read again: an
/// adaptive sweep labels each run once over its levels. threads: 0 for thread_count's default.
std::vector<std::pair<std::int64_t, std::string>> labels_of_sweep_file(const std::string& path,
                                                                       const cls::RobotThresholds& thresholds,
                                                                       bool multivariate = false, int threads = 0,
                                                                       const std::map<std::int64_t, std::string>* known = nullptr);

/// A run's robot label from its arrays as the file holds them (t: T sample times; omega: T x W;
/// yaw: T x J joint yaws), the samples from `transient` (s) on, the last joint's yaw as the
/// swing: classify_robot, or with `motion_only` classify_robot_motion (no exponent: what the
/// sweep's worker asks to decide whether a run needs the model tests).
cls::RobotEvidence robot_evidence(const std::vector<double>& t, const std::vector<double>& omega, std::size_t W,
                                  const std::vector<double>& yaw, std::size_t J, double transient,
                                  const cls::RobotThresholds& thresholds, bool motion_only = false);

/// What `classify` writes for one run (its label columns, sweep_schema.hpp) from its arrays
/// (as robot_evidence) and its attributes: status (not "ok": diverged or error), the statistics
/// window (statistics_start) and the model tests' verdict where the run has one. Data that are
/// not numbers (NaN, times that do not increase) give the label error and, in `unusable`, why.
LabelValues label_run(const std::vector<double>& t, const std::vector<double>& omega, std::size_t W,
                      const std::vector<double>& yaw, std::size_t J, const out::Attrs& attrs,
                      const cls::RobotThresholds& thresholds, bool multivariate = false, std::string* unusable = nullptr);

/// Returns the number of runs labelled; throws out::H5Error. The runs are read one after
/// another and labelled on `threads` threads (0: thread_count's default), a few per thread at a
/// time; the labels do not depend on the number of threads.
std::size_t label_sweep_file(const std::string& path);
std::size_t label_sweep_file(const std::string& path, const cls::RobotThresholds& thresholds, bool multivariate = false,
                             int threads = 0);

}  // namespace snake
