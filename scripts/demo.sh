#!/usr/bin/env bash
# Set-up + build + the main job on a small default: the (k, a) sweep of
# sweeps/examples/demo.toml (12 runs of 200 s, 5 cars, flat ground, statistics over the last 50 s) to out/demo.h5, its
# phase diagram out/demo_phase.png, and omega(t) of one run (as the paper's time-series
# figure) out/demo_run.png, the ground trace of that run out/demo_trace.png, and the
# browsable report out/demo_report/index.html. About 25 s on 2 cores after the build
# (measured: the sweep 15 s, its figures and report 6 s, the set-up check 4 s).
# --readme: also copy the phase diagram to docs/readme/ (the README's picture is made
# this way).
set -euo pipefail
README=0
for arg in "$@"; do
  case "$arg" in
    --readme) README=1 ;;
    *) echo "usage: bash scripts/demo.sh [--readme]" >&2; exit 2 ;;
  esac
done
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j2 --target snakesweep
mkdir -p out
"$BUILD"/sweeps/snakesweep run sweeps/examples/demo.toml -o out/demo.h5 --force
"$BUILD"/sweeps/snakesweep export out/demo.h5 --csv --force -o out/demo_summary.csv
/usr/bin/python3 scripts/plot_phase_diagram.py out/demo.h5 --x k --y a -o out/demo_phase.png
/usr/bin/python3 scripts/plot_run.py out/demo.h5 --run 000007 --last 2 -o out/demo_run.png
/usr/bin/python3 scripts/plot_trace.py out/demo.h5 --run 000007 -o out/demo_trace.png
"$BUILD"/sweeps/snakesweep report out/demo.h5 -o out/demo_report
echo "demo: wrote out/demo.h5, out/demo_summary.csv, out/demo_phase.png, out/demo_run.png, out/demo_trace.png,"
echo "      out/demo_report/index.html (open it in a browser)"
if [ "$README" = 1 ]; then
  mkdir -p docs/readme
  cp out/demo_phase.png docs/readme/demo_phase.png
  echo "demo: copied the phase diagram to docs/readme/"
fi
