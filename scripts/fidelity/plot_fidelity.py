"""Figures of the fidelity table (docs/validation/fidelity.md): snakesweep against the replica of the
original, from the two committed tables.

  /usr/bin/python3 scripts/fidelity/plot_fidelity.py [-o docs/validation/fidelity.png] [--format F] [--size S]

Left: mean |omega| against k (a = 1, 5 cars, t = 240-300 s). Middle: the first 60 s at k = 1
(mean |omega| in 4 s bins). Right: the snaking frequency and the last joint's yaw swing
against k.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import cases  # noqa: E402
from plot_common import add_figure_options, save_figure, subplots  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "docs/validation/fidelity.png"))
    ap.add_argument("--replica", default=os.path.join(ROOT, "tests/data/fidelity_oracle.tsv"))
    ap.add_argument("--snakesweep", default=os.path.join(ROOT, "tests/data/fidelity_snakesweep.tsv"))
    add_figure_options(ap)
    a = ap.parse_args()
    tables = {"replica of the original (ODE)": cases.read_table(a.replica),
              "snakesweep (Bullet)": cases.read_table(a.snakesweep)}
    styles = {"replica of the original (ODE)": dict(color="k", marker="o", ls="-"),
              "snakesweep (Bullet)": dict(color="tab:red", marker="s", ls="--")}
    # three panels side by side; stacked in a paper's column
    column = a.size == "one-column"
    fig, ax = subplots(a, (15, 4.2), *((3, 1) if column else (1, 3)), paper_aspect=2.4 if column else None)
    for label, t in tables.items():
        scan = sorted((float(r["k"]), r) for n, r in t.items() if n.startswith("k"))
        k = np.array([s[0] for s in scan])
        w = np.array([float(s[1]["mean_abs_omega"]) for s in scan])
        ax[0].plot(k, w, label=label, **styles[label])
        course = np.array([float(x) for x in t["k1"]["course"].split(",")])
        ax[1].plot(4 * np.arange(len(course)) + 2, course, label=label, **styles[label])
        moving = [s for s in scan if float(s[1]["mean_abs_omega"]) > 1]
        km = [s[0] for s in moving]
        ax[2].plot(km, [float(s[1]["yaw_freq"]) for s in moving], label=label + ": frequency", **styles[label])
        ax2 = ax[2].twinx() if label.startswith("replica") else ax2  # noqa: F821
        ax2.plot(km, [float(s[1]["yaw_amp"].split(",")[-1]) for s in moving], alpha=0.5,
                 label=label + ": swing", **{**styles[label], "marker": "^"})
    ax[0].set(xscale="log", xlabel="k (N)", ylabel="mean |omega| (rad/s), t = 240-300 s",
              title="5 cars, a = 1, flat, from rest")
    ax[1].set(xlabel="t (s)", ylabel="mean |omega| (rad/s), 4 s bins", title="k = 1: the first 60 s")
    ax[2].set(xscale="log", xlabel="k (N)", ylabel="snaking frequency (Hz)",
              title="the snaking (last joint's yaw): frequency, swing (triangles)")
    ax2.set_ylabel("yaw swing of the last joint (rad)")
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    for x in (ax[0], ax[2]):  # round ticks on the log k axes: 0.2, 0.5, 1, 2, 5
        x.xaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        x.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        x.xaxis.set_minor_formatter(NullFormatter())
    ax[0].legend(fontsize=8)  # the two sources' styles, the same in every panel
    for x in ax:
        x.grid(alpha=0.3)
    save_figure(fig, a, "plot_fidelity")


if __name__ == "__main__":
    main()
