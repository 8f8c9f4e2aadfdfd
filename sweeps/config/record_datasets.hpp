// The datasets of a run's group (/runs/<id>, docs/output.md) by name, and which of them a
// sweep keeps by default (the config key `record`): one list for the writer
// (sweeps/file/run_to_h5.cpp), the config reader and the docs.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <string>
#include <vector>

namespace snake {

/// Every dataset a run can record, in the group's order. box_pose exists only with boxes.
inline const std::vector<std::string>& record_dataset_names() {
    static const std::vector<std::string> names = {"t",         "omega",       "phi",     "x",    "head_pose", "tail_pose",
                                                   "com",       "joint_yaw",   "joint_pitch", "v_slope", "pose", "box_pose"};
    return names;
}

/// What a sweep keeps unless its config says `record`: what the labels (t, omega, joint_yaw),
/// the report (t, omega, pose) and the figure scripts (pose, box_pose, com, v_slope) read.
/// Left out: phi, x, head_pose, tail_pose (the head's and tail's x and y are columns of
/// pose), joint_pitch: 58 % of the phase-diagram example's file.
inline std::vector<std::string> default_record() {
    return {"t", "omega", "com", "joint_yaw", "v_slope", "pose", "box_pose"};
}

}  // namespace snake
