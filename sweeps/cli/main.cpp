// The `snakesweep` executable.
#include "sweeps/cli/cli_main.hpp"

int main(int argc, char** argv) { return snake::cli_main(argc, argv); }
