"""The `snakesweep` command of a pip-installed package: the program built with the module,
shipped inside the package (snakesweep/_bin/snakesweep) and run in this process's place."""
import os
import sys


def main():
    program = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_bin", "snakesweep")
    if not os.access(program, os.X_OK):
        sys.exit(f"snakesweep: the program {program} is missing from the installed package (reinstall it)")
    os.execv(program, [program] + sys.argv[1:])
