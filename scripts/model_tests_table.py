#!/usr/bin/python3
"""The table "The robot at other k" of docs/classify.md: 5 cars, flat, a = 1, forward start,
each row a `snakesweep simulate --model-tests` run and its data label from `snakesweep classify`.

    /usr/bin/python3 scripts/model_tests_table.py [--snakesweep build/sweeps/snakesweep] [--jobs 2]

About 5 minutes on 2 cores. Prints the table as docs/classify.md has it.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import tempfile

import h5py

# (k, duration in s, with the cross-distance test)
ROWS = [(1, 200, False), (1, 100, True), (2, 300, False), (3, 200, False), (5, 300, False), (5, 100, True)]


def run(binary, workdir, k, duration, cross):
    out = os.path.join(workdir, f"k{k}_d{duration}_{'cross' if cross else 'exp'}.h5")
    cmd = [binary, "simulate", "--cars", "5", "--k", str(k), "--a", "1", "--duration", str(duration), "--transient", "40",
           "--model-tests", "--json", "--force", "-o", out]
    if not cross:
        cmd.append("--no-cross-distance")
    result = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    subprocess.run([binary, "classify", out], check=True, capture_output=True)
    with h5py.File(out, "r") as f:
        s = f["summary"][0]
        label, k01 = s["label"].decode(), float(s["k01"])
    return result["model_tests"], label, k01


def row(k, duration, cross, tests, label, k01):
    ly = tests["lyapunov"]
    exponent = f"{ly['exponent']:.3f} +- {ly['uncertainty']:.3f}"
    if not cross:
        exponent += f" (half {ly['last_half']:.3f})"
    cd = tests.get("cross_distance")
    cross_text = f"nu {cd['nu']:.3f}, C {cd['correlation']:.2f} {cd['label'].replace('_', ' ')}" if cd else "-"
    k01_text = f"{k01:.3f}" if label in ("meandering", "irregular", "chaotic") else "-"
    return f"    {k:<3} {duration:<6} {label:<12} {k01_text:<9} {exponent:<31} {cross_text:<25} {ly['verdict']}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--snakesweep", default="build/sweeps/snakesweep")
    p.add_argument("--jobs", type=int, default=2)
    a = p.parse_args()
    binary = os.path.abspath(a.snakesweep)
    with tempfile.TemporaryDirectory() as workdir, concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = [pool.submit(run, binary, workdir, k, d, c) for k, d, c in ROWS]
        print("    k   D (s)  label        K (0-1)   model exponent (1/s)            cross-distance            verdict")
        for (k, d, c), fut in zip(ROWS, futures):
            print(row(k, d, c, *fut.result()), flush=True)


if __name__ == "__main__":
    main()
