#!/usr/bin/python3
"""A continuation's steady motion against the ramped parameter, from the table that
`snakesweep continuation ... -o T.tsv` writes: the velocity up the slope (or --value) on the
way out (solid) and back (dashed), one colour per case. Hysteresis shows as two branches.

    scripts/plot_continuation.py T.tsv [--value v_slope|mean_abs_omega|speed] -o PICTURE.png
                                 [--format png|svg|pdf] [--size screen|one-column|two-column]

The title names the ramp (train, parameter, range, step, time per step) from the table's
command line; legends and axes carry the units of the table's "# units:" line.

Prints the picture's number of distinct colours (a check that it is not blank).
Exit status 2 for a file that is not such a table.
"""
import argparse
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import (add_figure_options, command_flags, legend_beside, read_tsv, save_figure, subplots,  # noqa: E402
                         title_width, train_text)

NAMES = {"v_slope": "velocity up the slope", "mean_abs_omega": "mean |omega|", "speed": "planar speed"}
UNITS = {"v_slope": "m/s", "mean_abs_omega": "rad/s", "speed": "m/s", "time": "s"}  # tables without a units line


def table_units(comments):
    """{column: units} from the "# units: k N, slope 1, ..." line ("1": dimensionless; shown as none)."""
    units = dict(UNITS)
    for c in comments:
        if c.startswith("units:"):
            for item in c[len("units:"):].split(","):
                name, _, u = item.strip().partition(" ")
                units[name] = "" if u in ("1", "-") else u
    return units


def with_units(name, units):
    u = units.get(name, "")
    return f"{name} [{u}]" if u else name


def title(comments, parameter, units):
    """'5 cars, a = 1: slope from 0 to 0.1 in steps of 0.01, 60 s each, and back' from the command line."""
    if not comments:
        return ""
    flag = command_flags(comments[0])
    u = units.get(parameter, "")
    ramp = f"{parameter} from {flag.get('from', '?')} to {flag.get('to', '?')}{' ' + u if u else ''}"
    if "step" in flag:
        ramp += f" in steps of {flag['step']}"
    if "settle" in flag:
        ramp += f", {flag['settle']} s each"
    head = train_text(flag)
    return (head + ": " if head else "") + ramp + ("" if "one-way" in flag else ", and back")


def read_table(path):
    comments, header, body = read_tsv(path, "plot_continuation", lambda h: h[2:4] == ["leg", "time"] and "v_slope" in h,
                                      "a table of snakesweep continuation")
    return header, body, comments


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table")
    p.add_argument("--value", default="v_slope", choices=sorted(UNITS))
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    header, body, comments = read_table(a.table)
    units = table_units(comments)
    col = header.index(a.value)
    fig, ax = subplots(a, (6, 4))
    cases = sorted({r[0] for r in body}, key=float)
    colours = plt.cm.viridis(np.linspace(0, 0.85, max(1, len(cases))))
    for case, colour in zip(cases, colours):
        for leg, style in (("out", "-"), ("back", "--")):
            pts = [(float(r[1]), float(r[col])) for r in body if r[0] == case and r[2] == leg]
            if not pts:
                continue
            x, y = zip(*pts)
            u = units.get(header[0], "")
            label = f"{header[0]} = {case}{' ' + u if u else ''}, {leg}" if header[0] != "case" else leg
            ax.plot(x, y, style, marker="o", ms=3, color=colour, label=label)
    ax.axhline(0, color="0.6", lw=0.8)
    ax.set_xlabel(with_units(header[1], units))
    ax.set_ylabel(f"{NAMES[a.value]} [{units[a.value]}]")
    legend_beside(ax, a, fontsize="small")
    ax.set_title(textwrap.fill(title(comments, header[1], units), title_width(a)), fontsize="medium")
    save_figure(fig, a, "plot_continuation")


if __name__ == "__main__":
    main()
