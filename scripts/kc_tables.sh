#!/usr/bin/env bash
# k_c(start) and k_c(cycle) against the number of cars (1..8, a = 1) and against a (0.75..2,
# 5 cars): a table (TSV) and a figure each, in docs/validation/kc/ (or the folder given by OUT=...). One
# `snakesweep kc --vary` per table; its cases and trials run in parallel on all cores.
# Against the slope's grade (5 cars, a = 1) k_c is the continuation's (no train climbs from
# rest): one `snakesweep continuation` up the slope per k, then scripts/kc_climb.py.
#   scripts/kc_tables.sh [cars|a|slope|all] [--quick]
# --quick: k_c(start) only, tol 0.02 (about 10 min on 2 cores). Shorter trials are not quicker
# in a useful way: near k_c a train needs more than 40 s to start (5 cars: 0.63 with 40 s
# trials against 0.39 with the default 120 s).
set -euo pipefail
cd "$(dirname "$0")/.."
WHAT=${1:-all}
QUICK=()
if [ "${2:-}" = "--quick" ] || [ "${1:-}" = "--quick" ]; then
  QUICK=(--no-cycle --tol 0.02)
  [ "${1:-}" = "--quick" ] && WHAT=all
fi
OUT=${OUT:-docs/validation/kc}
mkdir -p "$OUT"
BIN=${SNAKESWEEP_BIN:-build/sweeps/snakesweep}
table() {  # name, then the kc arguments
  local name=$1; shift
  echo "kc_tables: $name ($*)" >&2
  "$BIN" kc "$@" "${QUICK[@]}" --force -o "$OUT/kc_$name.tsv"
  /usr/bin/python3 scripts/plot_kc.py "$OUT/kc_$name.tsv" -o "$OUT/kc_$name.png"
}
case "$WHAT" in cars|all) table cars --a 1 --vary cars=1,2,3,4,5,6,7,8 ;; esac
case "$WHAT" in a|all) table a --cars 5 --vary a=0.75,1,1.25,1.5,1.75,2 ;; esac
case "$WHAT" in slope|all)
  STEP=$([ ${#QUICK[@]} -gt 0 ] && echo 0.01 || echo 0.005)
  echo "kc_tables: slope (continuation up to 6 % in steps of $STEP)" >&2
  # both ways: a train runs towards +x or -x on the flat; each k climbs in the direction it runs
  for dir in up down; do
    to=$([ $dir = up ] && echo 0.06 || echo -0.06)
    "$BIN" continuation --cars 5 --a 1 --parameter slope --from 0 --to $to --step "$STEP" --one-way \
      --vary k=0.4,0.5,0.75,1,1.2,1.5,2,3 --force -o "$OUT/climb_$dir.tsv" > /dev/null
  done
  /usr/bin/python3 scripts/kc_climb.py "$OUT/climb_up.tsv" "$OUT/climb_down.tsv" -o "$OUT/kc_slope.tsv" \
    --figure "$OUT/kc_slope.png" ;;
esac
