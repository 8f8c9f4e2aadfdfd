// Every file snakesweep reads is first checked to be one: a regular file, not a FIFO (whose
// read would block until someone writes: `series FIFO` hung), a device (/dev/null read as an
// empty sweep, /dev/zero without end), a socket or a directory.
//
// Errors: none thrown; input_file_problem says what is wrong.
#pragma once

#include <string>

namespace snake::out {

/// "" if `path` is a regular file (through symlinks) that can be looked at, else why not:
/// "F: no such file", "F is a FIFO (a named pipe), not a file", "F is a directory, not a
/// file", ...
std::string input_file_problem(const std::string& path);

}  // namespace snake::out
