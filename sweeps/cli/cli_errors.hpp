// How a sub-command reports: one message "snakesweep CMD: error: WHAT" on standard error and
// one exit status per kind of failure, for every command alike (README, "Exit status"):
//   2 (kExitBadInput)  bad input: flags, configs, files read, an output that would overwrite
//                      an input; nothing was written;
//   1 (kExitFailure)   a failure while running: a write error, exhausted memory.
// A command throws (bad_input, failure, or the libraries' own errors) and run_command turns
// what it threw into the message and the status; warnings and notes get the same prefix.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace snake {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

/// A failure with its exit status; run_command prints what() after "snakesweep CMD: error: ".
class CommandError : public std::runtime_error {
public:
    CommandError(const std::string& what, int status) : std::runtime_error(what), status_(status) {}
    int status() const { return status_; }

private:
    int status_;
};

/// Throws CommandError(what, kExitBadInput).
[[noreturn]] void bad_input(const std::string& what);
/// Throws CommandError(what, kExitFailure).
[[noreturn]] void failure(const std::string& what);

/// "snakesweep CMD: warning: WHAT" on standard error.
void warning(const std::string& what);
/// "snakesweep CMD: WHAT" on standard error (a summary, "interrupted: ...").
void note(const std::string& what);

/// Runs sub-command `name` (its name then prefixes every message) and returns its exit
/// status: the command's own, or that of what it threw (see the file comment):
/// CommandError its status; OutputRefused, ConfigError, SeriesInputError, InvalidSpec,
/// CLI::ValidationError and a damaged or foreign file (out::H5Error) 2; SweepError its
/// status; write errors (out::H5WriteError, out::IoError), bad_alloc and the rest 1.
int run_command(const std::string& name, const std::function<int()>& command);

}  // namespace snake
