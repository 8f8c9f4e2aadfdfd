// Checks of the command line that every sub-command shares.
#pragma once

#include <string>
#include <vector>

namespace snake {

/// "" if no argument is a non-finite number, else the message: NaN and Inf are refused
/// everywhere ("--from nan: expected a finite number").
std::string non_finite_argument(int argc, char** argv);

}  // namespace snake
