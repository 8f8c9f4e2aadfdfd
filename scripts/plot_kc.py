#!/usr/bin/python3
"""k_c against one parameter, from the table that `snakesweep kc --vary NAME=... -o T.tsv`
writes: k_c(start) (from rest) and k_c(cycle) (by continuation) as their brackets, the
hysteresis region between them shaded.

    scripts/plot_kc.py T.tsv -o PICTURE.png   (or .svg)

Prints the picture's number of distinct colours (a check that it is not blank).
Exit status 2 for a file that is not such a table.
"""
import argparse
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from plot_common import (add_figure_options, command_flags, legend_beside, read_tsv, save_figure, subplots, table_number,  # noqa: E402
                         title_width, train_text)

COLUMNS = ["start_below", "start_above", "cycle_below", "cycle_above"]


def read_table(path):
    comments, header, body = read_tsv(path, "plot_kc", lambda h: h[1:5] == COLUMNS,
                                      "a table of snakesweep kc (header NAME, " + ", ".join(COLUMNS) + ")")

    value = table_number

    data = np.array([[value(c) for c in r[:5]] for r in body], dtype=float).reshape(-1, 5)
    return header[0], data, comments


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    name, d, comments = read_table(a.table)
    x = d[:, 0]
    fig, ax = subplots(a, (6, 4))
    for lo, hi, colour, label in ((1, 2, "tab:red", "$k_c$(start): from rest"),
                                  (3, 4, "tab:blue", "$k_c$(cycle): limit cycle lost")):
        found = np.isfinite(d[:, lo]) & np.isfinite(d[:, hi])  # not found / not searched: left out
        if not found.any():
            continue
        mid = 0.5 * (d[found, lo] + d[found, hi])
        ax.errorbar(x[found], mid, yerr=0.5 * (d[found, hi] - d[found, lo]), fmt="o-", color=colour, capsize=3,
                    label=label)
    ok = np.isfinite(d[:, 2]) & np.isfinite(d[:, 3])
    if ok.any():
        ax.fill_between(x[ok], d[ok, 3], d[ok, 2], color="0.85", label="rest and cycle coexist")
    if np.all(x == np.round(x)):  # a count (cars): whole-number ticks only
        from matplotlib.ticker import MaxNLocator

        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel(name)
    ax.set_ylabel("$k$ [N]")
    legend_beside(ax, a, fontsize="small")
    flags = command_flags(comments[0]) if comments else {}
    ax.set_title(textwrap.fill(f"$k_c$ against {name}" + (f" ({train_text(flags)})" if train_text(flags) else ""), title_width(a)),
                 fontsize="medium")
    save_figure(fig, a, "plot_kc")


if __name__ == "__main__":
    main()
