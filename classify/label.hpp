// The labels of a series (classify.hpp, multivariate.hpp) as a type, with one table of their
// spellings: the same words in text, JSON and the HDF5 files as before.
//
// Errors: throws nothing (label_from_string returns false for a word that is no label).
#pragma once

#include <ostream>
#include <string>

namespace snake::cls {

enum class Label { fixedpoint, periodic, quasiperiodic, chaotic, noise, undetermined };

/// "fixedpoint", "periodic", "quasiperiodic", "chaotic", "noise", "undetermined".
const char* to_string(Label label);
/// The label spelled `word`; false (and `label` untouched) if it is none.
bool label_from_string(const std::string& word, Label& label);

inline std::ostream& operator<<(std::ostream& o, Label label) { return o << to_string(label); }

}  // namespace snake::cls
