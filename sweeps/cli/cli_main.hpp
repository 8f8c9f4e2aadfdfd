// The `snakesweep` command line as a function: main (sweeps/cli/main.cpp) returns what it
// returns; the fork server of the tests (tests/sweeps/cli/cli_forkserver.cpp) calls it in a
// forked child.
#pragma once

namespace snake {

/// Parses argv (argv[0] the program's name) and runs the sub-command; returns the exit status
/// (0 done, 1 a failure while running, 2 bad input, 130 / 143 stopped by SIGINT / SIGTERM).
/// Under mpirun it starts and ends the MPI session. Call it once per process.
int cli_main(int argc, char** argv);

}  // namespace snake
