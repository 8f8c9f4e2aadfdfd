#!/bin/bash
# The readers of a large sweep file, timed: info, classify --dry-run, merge and report of a
# 10,000-run file (100 x 100 grid of 4 s runs of two cars; about 570 MB). Made once in DIR.
#
#   bash bench/bench_readers.sh SNAKESWEEP [OTHER_SNAKESWEEP] [DIR]
#
# With two binaries (e.g. a build of an older commit), each command runs with both, twice,
# alternately; the file is made by the first. Prints "binary command seconds peak-KB".
set -euo pipefail
A=$(realpath "$1"); B=${2:+$(realpath "$2")}; DIR=${3:-/tmp/snakesweep_bench_readers}
mkdir -p "$DIR"; cd "$DIR"
cat > tenk.toml <<'TOML'
name = "bench_readers"
[fixed]
cars = 2
duration = 4
transient = 2
record_rate = 20
[vary]
k = {from = 0.1, to = 3, num = 100}
a = {from = 0.5, to = 1.5, num = 100}
TOML
[ -f tenk.h5 ] || "$A" run tenk.toml -o tenk.h5 -q --no-classify --max-runs 10000 2>/dev/null
for rep in 1 2; do
  for bin in "$A" ${B:+"$B"}; do
    tag=$([ "$bin" = "$A" ] && echo first || echo second)
    rm -rf rep merged.h5
    for cmd in "info tenk.h5" "classify tenk.h5 --dry-run" "merge tenk.h5 -o merged.h5" "report tenk.h5 -o rep"; do
      /usr/bin/time -o t.txt -f "%e %M" "$bin" $cmd > /dev/null 2>&1
      printf '%-7s %-28s %6s s %8s KB\n' "$tag" "$cmd" $(cat t.txt)
      rm -rf rep merged.h5
    done
  done
done
