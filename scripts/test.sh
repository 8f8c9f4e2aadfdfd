#!/usr/bin/env bash
# Set-up + configure + build + tests. The default run leaves out the tests labelled "slow";
# `scripts/test.sh --slow` runs only those, `scripts/test.sh --all` runs everything.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DSNAKESWEEP_TESTS=ON
cmake --build "$BUILD" -j2
cd "$BUILD"
case "${1:-}" in
  --slow) ctest -L slow --output-on-failure -j2 ;;
  --all)  ctest --output-on-failure -j2 ;;
  *)      ctest -LE slow --output-on-failure -j2 ;;
esac
