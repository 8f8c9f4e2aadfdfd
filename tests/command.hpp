// Test helper: run a shell command with its standard output and error captured in files of
// the test's scratch directory (tests/test_tmp.hpp), and its exit status.
#pragma once

#include "tests/test_tmp.hpp"

#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace snake_test {

struct CommandResult {
    int status;                 ///< exit status (-1 if it did not exit normally)
    std::string out, err;
    std::string text() const { return out + err; }
};

/// Runs `command` (a shell command line); `tag` names the capture files.
inline CommandResult run_command(const std::string& command, const std::string& tag = "command") {
    const std::string out = tmp(tag + "_out.txt"), err = tmp(tag + "_err.txt");
    const int raw = std::system((command + " > " + out + " 2> " + err).c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

/// Runs the snakesweep executable with `args`.
inline CommandResult run_snakesweep(const std::string& args, const std::string& tag = "snakesweep") {
    return run_command(std::string(SNAKESWEEP_BIN) + " " + args, tag);
}

}  // namespace snake_test
