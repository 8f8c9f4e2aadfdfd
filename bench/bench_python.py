#!/usr/bin/python3
"""The Python module's cost against the command line's (docs/validation/benchmarks.md):
- simulate: a short run (the call's overhead shows) and a long one (the simulation's cost),
  from Python and as `snakesweep simulate -q -o FILE` (a process, the HDF5 file);
- series: a 20,000-point series from a numpy array and as `snakesweep series FILE.csv --json`;
- two simulations in two Python threads at once against one after another (the GIL released).
Best of --repeat rounds, wall seconds.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--bin build/sweeps/snakesweep] [--repeat 5]
"""
import argparse
import os
import subprocess
import tempfile
import threading
import time

import numpy as np

import snakesweep


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--bin", default="build/sweeps/snakesweep")
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args()
    d = tempfile.mkdtemp(prefix="bench_python_")
    out = os.path.join(d, "r.h5")

    def cli(*args):
        subprocess.run([a.bin, *map(str, args)], check=True, capture_output=True)

    print("| call | Python [s] | command line [s] |")
    print("|---|---|---|")
    for cars, duration in ((1, 0.1), (5, 60)):
        py = best(lambda: snakesweep.simulate(cars=cars, duration=duration), a.repeat)
        sh = best(lambda: cli("simulate", "--cars", cars, "--duration", duration, "-q", "--force", "-o", out), a.repeat)
        print(f"| simulate, {cars} car(s), {duration:g} s | {py:.4f} | {sh:.4f} |")
    x = np.empty(20000)
    x[0] = 0.4
    for i in range(1, len(x)):
        x[i] = 3.9 * x[i - 1] * (1 - x[i - 1])
    csv = os.path.join(d, "x.csv")
    with open(csv, "w") as f:
        f.write("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    py = best(lambda: snakesweep.series(x, 1.0), a.repeat)
    sh = best(lambda: cli("series", csv, "--column", "x", "--dt", 1, "--json"), a.repeat)
    print(f"| series, 20,000 points (logistic map) | {py:.4f} | {sh:.4f} |")

    def one():
        snakesweep.simulate(cars=5, duration=30)

    serial = best(lambda: (one(), one()), a.repeat)

    def two():
        ts = [threading.Thread(target=one) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    parallel = best(two, a.repeat)
    print(f"\ntwo 30 s runs of 5 cars: one after another {serial:.3f} s, in two Python threads {parallel:.3f} s "
          f"({serial / parallel:.2f}x)")


if __name__ == "__main__":
    main()
