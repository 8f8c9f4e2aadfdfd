#!/usr/bin/python3
"""A continuation's steady motion against the ramped parameter, from the table that
`snakesweep continuation ... -o T.tsv` writes: the velocity up the slope (or --value) on the
way out (solid) and back (dashed), one colour per case. Hysteresis shows as two branches.

    scripts/plot_continuation.py T.tsv [--value v_slope|mean_abs_omega|speed] -o PICTURE.png

Prints the picture's number of distinct colours (a check that it is not blank).
Exit status 2 for a file that is not such a table.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import read_tsv, save_and_count  # noqa: E402

UNITS = {"v_slope": "velocity up the slope (m/s)", "mean_abs_omega": "mean |omega| (rad/s)",
         "speed": "planar speed (m/s)"}


def read_table(path):
    comments, header, body = read_tsv(path, "plot_continuation", lambda h: h[2:4] == ["leg", "time"] and "v_slope" in h,
                                      "a table of snakesweep continuation")
    return header, body, comments


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table")
    p.add_argument("--value", default="v_slope", choices=sorted(UNITS))
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    header, body, comments = read_table(a.table)
    col = header.index(a.value)
    fig, ax = plt.subplots(figsize=(6, 4))
    cases = sorted({r[0] for r in body}, key=float)
    colours = plt.cm.viridis(np.linspace(0, 0.85, max(1, len(cases))))
    for case, colour in zip(cases, colours):
        for leg, style in (("out", "-"), ("back", "--")):
            pts = [(float(r[1]), float(r[col])) for r in body if r[0] == case and r[2] == leg]
            if not pts:
                continue
            x, y = zip(*pts)
            label = f"{header[0]} = {case}, {leg}" if header[0] != "case" else leg
            ax.plot(x, y, style, marker="o", ms=3, color=colour, label=label)
    ax.axhline(0, color="0.6", lw=0.8)
    ax.set_xlabel(header[1])
    ax.set_ylabel(UNITS[a.value])
    ax.legend(fontsize=7)
    if comments:
        ax.set_title(comments[0][:140], fontsize=5)
    save_and_count(fig, a.output, "plot_continuation")


if __name__ == "__main__":
    main()
