// Checks of the command line that every sub-command shares.
#pragma once

#include <string>
#include <vector>

namespace snake {

/// "" if no argument is a non-finite number, else the message: NaN and Inf are refused
/// everywhere ("--from nan: expected a finite number").
std::string non_finite_argument(int argc, char** argv);

/// "" if `output` may be written, else why not: "-" (standard output is not a file this
/// program writes), or the same file as one of `inputs` (it would be overwritten).
std::string bad_output(const std::string& output, const std::vector<std::string>& inputs);

/// Writes `text` to "<path>.partial" and renames it to `path`: whole or absent. Returns "" or
/// what failed.
std::string write_text_atomically(const std::string& path, const std::string& text);

}  // namespace snake
