#!/usr/bin/env bash
# Set-up + build + the main job on a small default: a 5-car train (a = 1, k = 2) on flat
# ground for 120 s, written to out/demo.h5, and a picture of omega(t) of the first and the
# last car (as the paper's time-series figure) in out/demo_omega.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DSNAKESWEEP_TESTS=OFF >/dev/null
cmake --build "$BUILD" -j2 --target snakesweep
mkdir -p out
"$BUILD"/sweeps/snakesweep simulate --cars 5 --a 1 --k 2 --duration 120 --transient 60 --force -o out/demo.h5
/usr/bin/python3 scripts/plot_run.py out/demo.h5 -o out/demo_omega.png
echo "demo: wrote out/demo.h5 and out/demo_omega.png"
