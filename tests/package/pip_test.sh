#!/usr/bin/env bash
# pip install . and pip wheel . offline, in throw-away virtual environments with the system's
# packages (numpy, h5py, pandas from Debian; setuptools and wheel the build requirements):
#   bash tests/package/pip_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
# The build folder's module and program are packaged as they are (SNAKESWEEP_PREBUILT: no
# second CMake build here; setup.py's own CMake build is what `pip install .` without it
# does). Checks: the package imports outside the source tree with the project's version, the
# `snakesweep` command is on the environment's PATH, and the wheel installed into a fresh
# environment passes the Python tests there (no PYTHONPATH: the installed package only). The
# environments are made without their own pip (ensurepip: 2.5 s each): Debian's pip, a system
# package, runs in them as `python -m pip` and installs into them.
set -euo pipefail
SRC=$1; BUILD=$2; WORK=$3
rm -rf "$WORK"; mkdir -p "$WORK/tmp"
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_CACHE_DIR=1
unset PYTHONPATH
VERSION=$(sed -n 's/^project(snakesweep VERSION \([0-9.]*\).*/\1/p' "$SRC/CMakeLists.txt")

/usr/bin/python3 -m venv --system-site-packages --without-pip "$WORK/install"
(cd "$SRC" && SNAKESWEEP_PREBUILT="$BUILD" "$WORK/install/bin/python" -m pip install -q --no-build-isolation --no-deps .)
cd "$WORK"
said=$("$WORK/install/bin/python" -c 'import snakesweep; print(snakesweep.__version__, snakesweep.__file__)')
echo "pip install .: $said"
case "$said" in "$VERSION $WORK/install/lib/python3"*"/site-packages/snakesweep/__init__.py") ;;
  *) echo "pip_test: wanted version $VERSION from the environment, got: $said" >&2; exit 1 ;; esac
[ -f "$(dirname "$("$WORK/install/bin/python" -c 'import snakesweep; print(snakesweep.__file__)')")/__init__.pyi" ] ||
  { echo "pip_test: the type stubs are not installed" >&2; exit 1; }
cli=$("$WORK/install/bin/snakesweep" --version)
[ "$cli" = "$VERSION" ] || { echo "pip_test: the installed snakesweep --version says '$cli', not $VERSION" >&2; exit 1; }

(cd "$SRC" && SNAKESWEEP_PREBUILT="$BUILD" "$WORK/install/bin/python" -m pip wheel -q --no-build-isolation --no-deps . -w "$WORK/wheels")
wheel=$(ls "$WORK"/wheels/snakesweep-"$VERSION"-*.whl)
echo "pip wheel .: $(basename "$wheel")"
/usr/bin/python3 -m venv --system-site-packages --without-pip "$WORK/fresh"
"$WORK/fresh/bin/python" -m pip install -q --no-deps "$wheel"
cd "$SRC/tests/python"
PATH="$WORK/fresh/bin:$PATH" SNAKESWEEP_TEST_TMP="$WORK/tmp" SNAKESWEEP_SOURCE_DIR="$SRC" \
  "$WORK/fresh/bin/python" -m unittest -q test_simulate test_simulation test_series test_sweep test_read
echo "pip_test: the wheel's package passes the Python tests in a fresh environment"
