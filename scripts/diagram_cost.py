#!/usr/bin/python3
"""What a whole phase diagram costs, side by side with the original simulation's replica.

Runs the diagram's sweep twice under /usr/bin/time, as configured (the sweep defaults: early
stop on, the model tests on the residual runs) and with `early_stop = false` (every run at
full length), both labelled as `run` labels them; then runs the replica of the original
(../shared/oracle/, plain ODE; built by its build.sh if --oracle is not given) on a sample of
the diagram's cells for --seconds each, and takes its CPU per simulated second, times the
grid's simulated seconds at full length, as the original's cost of the diagram (the original
has no early stop and no labels: its runs and nothing else). Prints a Markdown table for
docs/validation/benchmarks.md.

    /usr/bin/python3 scripts/diagram_cost.py [--config sweeps/examples/phase_diagram.toml]
        [--oracle build/oracle/lpz_replica] [--cells 6] [--seconds 60] [--threads 2] [--work DIR]

The replica's CPU per simulated second is measured with the run's set-up (a few tenths of a
second) included; its cells are spread over the grid (every n-th run id) so that the moving,
the resting and the irregular ones are all among them. Exit status 2 for bad input.
"""
import argparse
import os
import re
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from early_stop_validation import full_length  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WHO = "diagram_cost"


def fail(message):
    sys.stderr.write(f"{WHO}: {message}\n")
    sys.exit(2)


def timed(cmd):
    """Runs cmd under /usr/bin/time; returns (CPU seconds user + sys, wall seconds, stdout)."""
    p = subprocess.run(["/usr/bin/time", "-f", "TIME %U %S %e"] + cmd, capture_output=True, text=True)
    if p.returncode != 0:
        fail("failed: " + " ".join(cmd) + "\n" + p.stderr[-2000:])
    user, sys_, wall = re.findall(r"TIME ([0-9.]+) ([0-9.]+) ([0-9.]+)", p.stderr)[-1]
    return float(user) + float(sys_), float(wall), p.stdout


def oracle_binary(given, work):
    if given:
        if not os.access(given, os.X_OK):
            fail(f"--oracle {given}: not an executable")
        return given
    script = os.path.join(ROOT, "..", "shared", "oracle", "build.sh")
    if not os.path.exists(script):
        fail("no --oracle given and no ../shared/oracle/build.sh to build the replica with")
    p = subprocess.run(["bash", script, os.path.join(work, "oracle")], capture_output=True, text=True)
    if p.returncode != 0:
        fail("building the replica failed:\n" + p.stderr[-2000:])
    return p.stdout.strip().splitlines()[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=os.path.join(ROOT, "sweeps", "examples", "phase_diagram.toml"))
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "sweeps", "snakesweep"))
    ap.add_argument("--oracle", help="the replica's binary (default: built by ../shared/oracle/build.sh)")
    ap.add_argument("--cells", type=int, default=6, help="cells of the diagram the replica runs")
    ap.add_argument("--seconds", type=float, default=60, help="simulated seconds of each replica run")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--work", default="/tmp/diagram_cost")
    a = ap.parse_args()
    if a.cells < 1 or not (a.seconds > 0):
        fail("--cells must be >= 1 and --seconds > 0")
    if not os.path.exists(a.config):
        fail(f"{a.config}: no such config")
    os.makedirs(a.work, exist_ok=True)
    runs = {}
    for tag, config in (("as configured", a.config), ("early_stop = false", full_length(a.config, os.path.join(a.work, "full.toml")))):
        out = os.path.join(a.work, ("es" if tag == "as configured" else "full") + ".h5")
        cpu, wall, _ = timed([a.binary, "run", config, "-o", out, "--threads", str(a.threads), "--force", "-q"])
        with h5py.File(out, "r") as f:
            s = f["summary"][:]
        runs[tag] = (cpu, wall, s)
    s = runs["early_stop = false"][2]
    full_seconds = float(np.sum(s["duration"]))
    if np.any(s["cars"] < 2):
        fail("the replica has no single car (cars >= 2)")
    oracle = oracle_binary(a.oracle, a.work)
    pick = np.unique(np.linspace(0, len(s) - 1, a.cells).round().astype(int))
    per_second = []
    rows = []
    for i in pick:
        r = s[i]
        cpu, _, _ = timed([oracle, f"k={float(r['k']):.10g}", f"a={float(r['a']):.10g}", f"cars={int(r['cars'])}",
                           f"slope={float(r['slope']):.10g}", f"T={a.seconds:g}", "t0=0", "print=1000000"])
        per_second.append(cpu / a.seconds)
        label = r["label"].decode() if "label" in s.dtype.names else ""
        rows.append((float(r["k"]), float(r["a"]), label, cpu / a.seconds))
    replica = float(np.mean(per_second)) * full_seconds
    print(f"## The diagram's cost against the original (`scripts/diagram_cost.py`)\n")
    print(f"`{os.path.relpath(a.config, ROOT)}`: {len(s)} runs, {full_seconds:.0f} simulated s at full length; "
          f"{a.threads} threads; the replica on {len(pick)} of its cells for {a.seconds:g} s each.\n")
    print("| replica cell (k, a) | label (snakesweep) | replica CPU per simulated s |")
    print("|---|---|---|")
    for k, aa, label, c in rows:
        print(f"| {k:.3g}, {aa:.3g} | {label} | {c:.3f} s |")
    print()
    print("| what | CPU (user + sys) | wall | against the original |")
    print("|---|---|---|---|")
    print(f"| the original (replica, estimated: {np.mean(per_second):.3f} s per simulated s x {full_seconds:.0f} s) | "
          f"{replica:.0f} s | - | 1 |")
    for tag in ("early_stop = false", "as configured"):
        cpu, wall, _ = runs[tag]
        print(f"| snakesweep run + labels, {tag} | {cpu:.1f} s | {wall:.1f} s | {replica / cpu:.1f}x less |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
