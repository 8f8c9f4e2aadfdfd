#!/usr/bin/env bash
# Set-up + build + the main job on a small default: the (k, a) sweep of
# sweeps/examples/demo.toml (12 runs of 60 s, 5 cars, flat ground) to out/demo.h5, its
# phase diagram out/demo_phase.png, and omega(t) of one run (as the paper's time-series
# figure) out/demo_run.png. About half a minute on 2 cores after the build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j2 --target snakesweep
mkdir -p out
"$BUILD"/sweeps/snakesweep run sweeps/examples/demo.toml -o out/demo.h5 --force
"$BUILD"/sweeps/snakesweep export out/demo.h5 --csv -o out/demo_summary.csv
/usr/bin/python3 scripts/plot_phase_diagram.py out/demo.h5 --x k --y a -o out/demo_phase.png
/usr/bin/python3 scripts/plot_run.py out/demo.h5 --run 000007 --last 2 -o out/demo_run.png
echo "demo: wrote out/demo.h5, out/demo_summary.csv, out/demo_phase.png, out/demo_run.png"
