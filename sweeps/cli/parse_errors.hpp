// What a command line that does not parse gets: the sub-command it was for, the flag it does
// not know with the closest one it does ("did you mean --duration?"), and where the flags are
// listed; CLI11's other messages with the sub-command named.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace snake {

/// The message (ending in a newline) for `e`, thrown by `app.parse`.
std::string parse_error_text(const CLI::App& app, const CLI::ParseError& e);

}  // namespace snake
