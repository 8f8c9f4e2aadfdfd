// The command line recorded in what a command writes (a file's `config` attribute, a table's
// first line), read back from CLI11's own record of the parse, so that a new flag cannot be
// left out: "snakesweep kc --cars 5 --k-lo 0.1 ...".
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace snake {

/// "snakesweep NAME" and, in the order the command defines them, every option that was given
/// (as given) and every option with a default that was not (its default), so that the line
/// reproduces the result even if a default changes. Options that choose only where and how
/// the result is shown (-o, --json, --quiet, --force, --threads, --record-h5, --curve, --yes)
/// are left out. Values with characters a shell would split or expand are single-quoted.
std::string recorded_command_line(const CLI::App& command);

}  // namespace snake
