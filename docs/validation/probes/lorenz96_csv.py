#!/usr/bin/env python3
"""Writes a Lorenz-96 series (F = 8, sampled every 0.05) as CSV (t, x0 .. x{N-1}), for
`snakesweep series FILE.csv --columns ...` on series longer than the tests' (docs/classify.md).

    /usr/bin/python3 docs/validation/probes/lorenz96_csv.py --n 10 --points 100000 --out l96.csv
    build/sweeps/snakesweep series l96.csv --columns x0,x3,x6
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reservoir_l96 import lorenz96  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--n", type=int, default=10)
    p.add_argument("--points", type=int, default=100000)
    p.add_argument("--seed", type=int, default=3)
    p.add_argument("--out", required=True)
    a = p.parse_args()
    x = lorenz96(a.n, a.points, seed=a.seed)
    with open(a.out, "w") as f:
        f.write("t," + ",".join(f"x{i}" for i in range(a.n)) + "\n")
        for i, row in enumerate(x):
            f.write(f"{i * 0.05:.2f}," + ",".join(f"{v:.10g}" for v in row) + "\n")


if __name__ == "__main__":
    main()
