#!/usr/bin/env bash
# Fuzzes the readers of untrusted files with libFuzzer (clang): the config reader (fuzz_toml),
# the series CSV reader (fuzz_csv) and the HDF5 reading layer (fuzz_h5), each for SECONDS
# (default 60) from the committed seed corpus fuzz/corpus/<target>/. New inputs go to
# build-fuzz/corpus/<target>/ (the committed seeds are not changed); a crash, a sanitizer
# report or a time-out is saved as build-fuzz/findings/<target>/crash-* and the script exits 1.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(fuzz_toml fuzz_csv fuzz_h5)
bash scripts/setup.sh
# clang with its fuzzer runtime and OpenMP runtime (only for fuzzing: not in setup.sh)
missing=()
for p in clang libomp-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
BUILD=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNAKESWEEP_BUILD_TESTS=OFF \
  -DSNAKESWEEP_FUZZ=ON > "$BUILD.configure.log"
cmake --build "$BUILD" -j2 --target "${TARGETS[@]}"
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t" findings="$BUILD/findings/$t"
  mkdir -p "$corpus" "$findings"
  echo "fuzz: $t for $SECONDS_EACH s"
  if ! "$BUILD/fuzz/$t" "$corpus" "fuzz/corpus/$t" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=4096 \
      -max_len=262144 -artifact_prefix="$findings/" -print_final_stats=1 > "$BUILD/$t.log" 2>&1; then
    status=1
    echo "fuzz: $t: FINDING (see $BUILD/$t.log and $findings/)"
    grep -m1 -E "ERROR: |runtime error|deadly signal" "$BUILD/$t.log" || true
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$BUILD/$t.log" | sed "s/^/fuzz: $t: /" || true
done
exit $status
