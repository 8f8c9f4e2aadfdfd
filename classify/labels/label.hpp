// The labels of a series (classify.hpp, multivariate.hpp) and of a robot run (robot_labels.hpp,
// the sweep file's `label` column) as types, each with one table of their spellings: the
// same words in text, JSON and the HDF5 files as before.
//
// Errors: throws nothing but std::bad_alloc (label_from_string returns false for a word that is no label).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace snake::cls {

enum class Label { fixedpoint, periodic, quasiperiodic, chaotic, noise, undetermined };

/// "fixedpoint", "periodic", "quasiperiodic", "chaotic", "noise", "undetermined".
const char* to_string(Label label);
/// The label spelled `word`; false (and `label` untouched) if it is none.
bool label_from_string(const std::string& word, Label& label);

inline std::ostream& operator<<(std::ostream& o, Label label) { return o << to_string(label); }

/// A robot run: its motion (robot_labels.hpp), or how the run ended when it did not end well
/// (diverged: a physical blow-up; error: the run failed or its data are unusable). In physical
/// order: at rest, forth and back, straight, a regular swing, an irregular one (moving, neither
/// straight nor a regular swing, chaos not shown), chaotic (a positive exponent shown: the
/// model's twin exponent or a resolved data exponent).
enum class RobotLabel { stationary, oscillating, straight, meandering, irregular, chaotic, diverged, error };

/// "stationary", "oscillating", "straight", "meandering", "irregular", "chaotic", "diverged", "error".
const char* to_string(RobotLabel label);
/// The robot label spelled `word`; false (and `label` untouched) if it is none.
bool robot_label_from_string(const std::string& word, RobotLabel& label);

inline std::ostream& operator<<(std::ostream& o, RobotLabel label) { return o << to_string(label); }

/// One robot label as every reader shows it: the one label table (`snakesweep keys --labels
/// [--json]`, Python's snakesweep.labels(), the report's legend, the figure scripts).
struct RobotLabelInfo {
    RobotLabel label;
    const char* name;     ///< to_string(label)
    const char* colour;   ///< "#rrggbb"; the table's colours stay apart for colour-blind readers
                          ///< and in greyscale (tests/classify/label_colours.py)
    const char* hatch;    ///< a matplotlib hatch pattern ("" none): irregular, chaos not shown, is hatched
    const char* meaning;  ///< what the label claims, in one line
};
/// Every robot label in physical order (the enum's).
const std::vector<RobotLabelInfo>& robot_label_table();
/// The table as JSON: an array of objects {name, colour, hatch, meaning}, in physical order.
std::string robot_label_table_json();

}  // namespace snake::cls
