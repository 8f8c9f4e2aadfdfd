#!/usr/bin/python3
"""Convergence of the 5-car train in the physics step and the solver iterations.

For four modes of the 5-car train at a = 1 (snaking at k = 0.6, 1 and 2, irregular at
k = 5), runs `snakesweep simulate` for 300 s (statistics over 200-300 s) at the default
reference setting (dt = 1 ms, 20 iterations, warm start) and at halved step / doubled
iterations, without warm start, and at cheaper settings (the presets' candidates), and prints
the mean |omega| of the wheels, the mean planar speed and a mode signature (yaw swing of the
last joint, left-right wheel difference, heading range).

    /usr/bin/python3 scripts/convergence_study.py [--bin build/sweeps/snakesweep] [--out DIR] [--jobs 2] [--reuse]
"""
import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import h5py
import numpy as np

MODES = [  # (label, a, k, extra flags)
    ("(a=1, k=0.6)", 1.0, 0.6, []),
    ("(a=1, k=1)", 1.0, 1.0, []),
    ("(a=1, k=2)", 1.0, 2.0, []),
    ("(a=1, k=5)", 1.0, 5.0, []),
]
SETTINGS = [  # (label, dt, iterations, warm start); the first is the reference
    ("ref dt=1ms it=20", 0.001, 20, 1),
    ("dt/2 = 0.5ms it=20", 0.0005, 20, 1),
    ("it x2 = 40", 0.001, 40, 1),
    ("dt/2 and it x2", 0.0005, 40, 1),
    ("it=10 (preset reference)", 0.001, 10, 1),
    ("it=5", 0.001, 5, 1),
    ("it=15, no warm start", 0.001, 15, 0),
    ("it=40, no warm start", 0.001, 40, 0),
    ("dt=2ms it=5", 0.002, 5, 1),
    ("dt=2ms it=10 (defaults)", 0.002, 10, 1),
    ("dt=3ms it=10", 0.003, 10, 1),
    ("dt=3ms it=12", 0.003, 12, 1),
    ("dt=3ms it=15", 0.003, 15, 1),
    ("dt=4ms it=8", 0.004, 8, 1),
    ("dt=4ms it=16", 0.004, 16, 1),
]


def run(binary, out, a, k, extra, dt, it, warm, reuse):
    name = os.path.join(out, f"a{a}_k{k}_dt{dt}_it{it}_warm{warm}.h5")
    if not (reuse and os.path.exists(name)):
        cmd = [binary, "simulate", "--a", str(a), "--k", str(k), "--dt", str(dt), "--solver-iterations", str(it),
               "--warm-start", str(warm),
               "--duration", "300", "--transient", "200", "--record-rate", "100", "-q", "--force", "-o", name] + extra
        subprocess.run(cmd, check=True)
    with h5py.File(name, "r") as f:
        r = f["runs/000000"]
        t = r["t"][:]
        m = t >= 200
        om = r["omega"][:][m]
        yaw = r["joint_yaw"][:][m]
        hp = r["head_pose"][:][m]
        s = f["summary"][0]
        return dict(mean_omega=float(s["mean_abs_omega"]), mean_speed=float(s["mean_speed"]),
                    yaw_std=float(yaw[:, -1].std()), lr=float(np.std(om[:, 0] - om[:, 1])),
                    heading=float(np.ptp(hp[:, 3])), wall=float(s["wall_time"]))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", default="build/sweeps/snakesweep")
    p.add_argument("--out", default="build/convergence")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--reuse", action="store_true",
                   help="keep run files already in --out (they may come from an older engine: off by default)")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    jobs = [(ml, a, k, extra, sl, dt, it, w) for (ml, a, k, extra) in MODES for (sl, dt, it, w) in SETTINGS]
    with ThreadPoolExecutor(args.jobs) as ex:
        results = list(ex.map(lambda j: run(args.bin, args.out, j[1], j[2], j[3], j[5], j[6], j[7], args.reuse), jobs))
    base = {}
    print(f"{'mode':26s} {'setting':25s} {'mean|omega|':>10s} {'d_omega':>8s} {'speed':>7s} {'d_speed':>8s} "
          f"{'yaw_std':>8s} {'L-R std':>8s} {'heading':>8s} {'x_real':>7s}")
    for j, r in zip(jobs, results):
        ml, sl = j[0], j[4]
        if sl.startswith("ref"):
            base[ml] = r
        b = base[ml]
        dw = (r["mean_omega"] - b["mean_omega"]) / abs(b["mean_omega"]) * 100 if b["mean_omega"] else 0.0
        dv = (r["mean_speed"] - b["mean_speed"]) / abs(b["mean_speed"]) * 100 if b["mean_speed"] else 0.0
        print(f"{ml:26s} {sl:25s} {r['mean_omega']:10.3f} {dw:7.2f}% {r['mean_speed']:7.3f} {dv:7.2f}% "
              f"{r['yaw_std']:8.3f} {r['lr']:8.2f} {r['heading']:8.2f} {300 / r['wall']:7.1f}")


if __name__ == "__main__":
    sys.exit(main())
