#!/usr/bin/python3
"""Phase diagram of a sweep: one summary column (default: mean wheel speed |omega|) over two
swept parameters, from the /summary table of a snakesweep HDF5 file. Runs that did not move
(|mean omega| below --still) are marked as stationary, diverged runs with a cross.

    scripts/plot_phase_diagram.py OUT.h5 [--x k] [--y a] [--value mean_abs_omega] -o PICTURE.png
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--x", help="parameter on the x axis (default: the last swept one)")
    p.add_argument("--y", help="parameter on the y axis (default: the one before it)")
    p.add_argument("--value", default="mean_abs_omega", help="summary column to colour by")
    p.add_argument("--still", type=float, default=0.5, help="|mean omega| below this (rad/s): stationary")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    with h5py.File(a.file, "r") as f:
        s = f["summary"][:]
        swept = [x for x in str(f.attrs.get("swept", "")).split(",") if x]
        units = {k[len("units."):]: v for k, v in f["summary"].attrs.items() if k.startswith("units.")}
        name = str(f.attrs.get("config_name", ""))
    if len(s) == 0:
        sys.exit("plot_phase_diagram: the summary table is empty")
    x = a.x or (swept[-1] if swept else "k")
    y = a.y or (swept[-2] if len(swept) > 1 else "a")
    for col in (x, y, a.value):
        if col not in s.dtype.names:
            sys.exit(f"plot_phase_diagram: no column '{col}' in /summary")
    xs, ys = np.unique(s[x]), np.unique(s[y])
    grid = np.full((len(ys), len(xs)), np.nan)
    for row in s:
        i, j = np.searchsorted(ys, row[y]), np.searchsorted(xs, row[x])
        v = row[a.value]
        grid[i, j] = v if np.isnan(grid[i, j]) else max(grid[i, j], v)  # other axes: the largest
    fig, ax = plt.subplots(figsize=(7, 5))
    ix = np.arange(len(xs))
    iy = np.arange(len(ys))
    im = ax.pcolormesh(ix, iy, grid, shading="nearest", cmap="viridis")
    cb = fig.colorbar(im, ax=ax)
    cb.set_label(f"{a.value} [{units.get(a.value, '')}]")
    def text(col):
        return [v.decode() if isinstance(v, bytes) else str(v) for v in s[col]]

    status = text("status")
    labels = text("label") if "label" in s.dtype.names else [""] * len(s)
    short = {"stationary": "S", "oscillating": "O", "straight": "St", "meandering": "M", "chaotic": "C", "diverged": "D"}
    for row, st, lab in zip(s, status, labels):
        j, i = np.searchsorted(xs, row[x]), np.searchsorted(ys, row[y])
        if st != "ok":
            ax.plot(j, i, "rx", ms=10)
        elif abs(row["mean_omega"]) < a.still:
            ax.plot(j, i, "wo", ms=6, mfc="none")
        if lab:
            ax.text(j, i + 0.28, short.get(lab, lab), ha="center", va="center", color="w", fontsize=8)
    ax.set_xticks(ix, [f"{v:.3g}" for v in xs])
    ax.set_yticks(iy, [f"{v:.3g}" for v in ys])
    ax.set_xlabel(f"{x} [{units.get(x, '')}]".replace(" []", ""))
    ax.set_ylabel(f"{y} [{units.get(y, '')}]".replace(" []", ""))
    legend = "S stationary, O oscillating, St straight, M meandering, C chaotic; x diverged"
    ax.set_title((name + ": " if name else "") + legend, fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)


if __name__ == "__main__":
    main()
