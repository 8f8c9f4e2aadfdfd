#!/usr/bin/python3
"""Draws one run of a snakesweep HDF5 file: omega(t) of one wheel of the first and of the
last car (top, as the paper's time-series figure), the joint yaw angles (middle) and the
ground track of the head and the tail (bottom).

    scripts/plot_run.py FILE.h5 [--run 000000] [--last 10] -o PICTURE.png   (or .svg)

Prints the picture's number of distinct colours. Exit status 2 for bad input.
"""
import argparse
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from plot_common import add_figure_options, fail, legend_beside, open_sweep, run_id_of, save_figure, subplots, title_width  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", default=None, help="run id under /runs (default: the first)")
    p.add_argument("--last", type=float, default=10.0, help="seconds of the time series to show (end of the run)")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    sweep = open_sweep(a.file, "plot_run")
    if not len(sweep.runs):
        fail("plot_run", f"{a.file} has no runs")
    run_id = run_id_of(a.run, "plot_run") if a.run else sorted(sweep.runs)[0]
    if run_id not in sweep.runs:
        fail("plot_run", f"{a.file} has no run {run_id:06d}")
    r = sweep.runs[run_id].arrays
    for need in ("t", "omega", "joint_yaw"):
        if need not in r:
            fail("plot_run", f"{a.file}: run {run_id:06d} has no {need} dataset (the sweep's record key left it out)")
    t, om, yaw = r["t"], r["omega"], r["joint_yaw"]
    if "head_pose" in r:
        head, tail = r["head_pose"], r["tail_pose"]
    elif "pose" in r:  # a sweep's default record: the first and the last car's x, y from pose
        head, tail = r["pose"][:, 0:2], r["pose"][:, -3:-1]
    else:
        fail("plot_run", f"{a.file}: run {run_id:06d} has no pose dataset (the sweep's record key left it out)")
    attrs = sweep.runs[run_id].attrs
    m = t >= t[-1] - a.last
    fig, ax = subplots(a, (8, 9), 3, 1)
    ax[0].plot(t[m], om[m, 0], label="first car, left wheel")
    ax[0].plot(t[m], om[m, -2], label="last car, left wheel")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel(r"$\omega$ [rad/s]")
    legend_beside(ax[0], a, fontsize="small")
    # the parameters to 4 significant digits (a swept k of 3.259183 reads 3.259)
    title = (f"{int(attrs['cars'])} cars, a = {attrs['a']:.4g}, k = {attrs['k']:.4g} N" +
             (f", grade {attrs['slope']:.4g}" if attrs.get("slope", 0) else ""))
    ax[0].set_title(textwrap.fill(title, title_width(a)))
    for j in range(yaw.shape[1]):
        ax[1].plot(t[m], yaw[m, j], lw=0.8, label=f"joint {j}")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("joint yaw [rad]")
    if yaw.shape[1]:
        legend_beside(ax[1], a, fontsize=7, ncol=1 if yaw.shape[1] <= 8 else 2)
    # head and tail in styles of their own (their tracks often coincide), start and end marked
    ax[2].plot(head[:, 0], head[:, 1], "-", lw=1.2, label="head")
    ax[2].plot(tail[:, 0], tail[:, 1], "--", lw=0.8, label="tail")
    ax[2].plot(head[0, 0], head[0, 1], "ko", ms=4, label="start")
    ax[2].plot(head[-1, 0], head[-1, 1], "ks", ms=4, mfc="white", label="end")
    ax[2].set_aspect("equal", adjustable="datalim")
    ax[2].set_xlabel("x [m] (uphill)" if attrs.get("slope", 0) else "x [m]")
    ax[2].set_ylabel("y [m]")
    legend_beside(ax[2], a, fontsize=8)
    save_figure(fig, a, "plot_run")


if __name__ == "__main__":
    main()
