#!/usr/bin/env bash
# Set-up + configure + build + tests. The default run leaves out the tests labelled "slow";
# `scripts/test.sh --slow` runs only those, `scripts/test.sh --all` runs everything.
# `scripts/test.sh --sanitize` builds with AddressSanitizer + UndefinedBehaviorSanitizer in
# build-sanitize/ and runs the default tests there. ASan's options: detect_leaks=0 (OpenMPI's
# known leaks at exit), verify_asan_link_order=0 (the fault injector is LD_PRELOADed ahead of
# ASan's runtime); the memory-bound test also gets quarantine_size_mb=0 (tests/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${BUILD_DIR:-build}
EXTRA=()
if [ "${1:-}" = "--sanitize" ]; then
  BUILD=${BUILD_DIR:-build-sanitize}
  EXTRA=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNAKESWEEP_SANITIZE=ON)
  export ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0:abort_on_error=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DSNAKESWEEP_BUILD_TESTS=ON "${EXTRA[@]}"
cmake --build "$BUILD" -j2
cd "$BUILD"
case "${1:-}" in
  --slow) ctest -L slow --output-on-failure -j2 ;;
  --all)  ctest --output-on-failure -j2 ;;
  --sanitize) ctest -LE slow --output-on-failure -j2 ;;
  *)      ctest -LE slow --output-on-failure -j2 ;;
esac
