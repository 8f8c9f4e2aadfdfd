"""Shared by the Python module's tests: the snakesweep executable (SNAKESWEEP_BIN), a scratch
directory, and running the command line."""
import os
import subprocess
import tempfile

BIN = os.environ.get("SNAKESWEEP_BIN", "snakesweep")
SOURCE = os.environ.get("SNAKESWEEP_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))


def scratch():
    """A fresh directory under the build's test tmp (or the system's)."""
    base = os.environ.get("SNAKESWEEP_TEST_TMP")
    if base:
        os.makedirs(base, exist_ok=True)
    return tempfile.mkdtemp(prefix="python_", dir=base)


def cli(*args, check=True):
    """Runs `snakesweep ARGS`; the CompletedProcess (text)."""
    r = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"snakesweep {' '.join(map(str, args))} exited {r.returncode}: {r.stderr}")
    return r
