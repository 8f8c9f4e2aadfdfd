#!/usr/bin/python3
"""An adaptive phase diagram beside the full grid it samples (docs/adaptive.md): both drawn
with the same colours, the adaptive one filled from the cells it kept (a point not run takes
its cell's corners' label; a file from before the cells were stored: its nearest run's), the
cells where the two disagree outlined.

    scripts/plot_adaptive_vs_full.py ADAPTIVE.h5 FULL.h5 [--x k] [--y a] -o PICTURE.png

Prints how many runs each took, how many cells the filled diagram gets wrong, and the
picture's number of distinct colours. Exit status 2 for bad input.
"""
import argparse
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from plot_common import (add_figure_options, adaptive_cells, cell_fill, fail, import_snakesweep, label_colours,  # noqa: E402
                         label_hatches, legend_beside, nearest_fill, open_sweep, save_figure, subplots, summary_records)
from plot_phase_diagram import axis_label, text  # noqa: E402

WHO = "plot_adaptive_vs_full"


def labels_on_grid(path, x, y):
    sweep = open_sweep(path, WHO)  # snakesweep.open: the program's reader, either format
    s = summary_records(sweep)
    grids = sweep.grid if "adaptive_levels" in sweep.attrs else {}
    kept = adaptive_cells(sweep, x, y)
    if "label" not in s.dtype.names:
        fail(WHO, f"{path} is not labelled (snakesweep classify {path})")
    for col in (x, y):
        if col not in s.dtype.names:
            fail(WHO, f"no column '{col}' in /summary of {path}")
    xs = np.asarray(grids[x]) if x in grids else np.unique(s[x])
    ys = np.asarray(grids[y]) if y in grids else np.unique(s[y])
    grid = np.full((len(ys), len(xs)), "", dtype=object)
    ix = {v: i for i, v in enumerate(xs)}
    iy = {v: i for i, v in enumerate(ys)}
    for row, lab in zip(s, text(s["label"])):
        if row[x] not in ix or row[y] not in iy:
            fail(WHO, f"{path}: run at {x} = {row[x]}, {y} = {row[y]} is off the grid")
        grid[iy[row[y]], ix[row[x]]] = lab
    return xs, ys, grid, len(s), kept


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("adaptive")
    p.add_argument("full")
    p.add_argument("--x", default="k")
    p.add_argument("--y", default="a")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    xs, ys, ga, na, kept = labels_on_grid(a.adaptive, a.x, a.y)
    xf, yf, gf, nf, _ = labels_on_grid(a.full, a.x, a.y)
    if not (np.array_equal(xs, xf) and np.array_equal(ys, yf)):
        fail(WHO, "the two files do not sample the same grid")
    if (gf == "").any():
        fail(WHO, f"{a.full} does not cover its grid (is it the full sweep?)")
    if kept is None:
        fa = nearest_fill(ga, ga == "")
    else:  # the cells' corners' labels, as codes
        names = sorted(set(ga.ravel()) - {""})
        codes = np.vectorize(lambda v: float(names.index(v)) if v else np.nan)(ga)
        filled = cell_fill(codes, ga == "", kept, True)
        fa = np.vectorize(lambda v: names[int(v)] if np.isfinite(v) else "undetermined")(filled).astype(object)
    wrong = fa != gf
    colour = label_colours(WHO)  # the program's label table (snakesweep keys --labels)
    hatches = label_hatches(WHO)
    table = import_snakesweep(WHO).keys()  # the parameters' short names and units
    short = {k["name"]: k["label"] for k in table}
    units = {k["name"]: k["units"] for k in table}
    present = [lab for lab in colour if lab in set(gf.ravel()) | set(fa.ravel())]
    present += sorted((set(gf.ravel()) | set(fa.ravel())) - set(present))
    code = {lab: i for i, lab in enumerate(present)}
    cmap = ListedColormap([colour.get(lab, "#999999") for lab in present])
    fig, axes = subplots(a, (13, 5), 1, 2, sharey=True, paper_aspect=1.1)
    for ax, g, title in ((axes[0], fa, f"adaptive: {na} runs, cells not run from " + ("the nearest" if kept is None else "their cell's corners")),
                         (axes[1], gf, f"full grid: {nf} runs")):
        ax.pcolormesh(np.arange(len(xs)), np.arange(len(ys)), np.vectorize(code.get)(g).astype(float),
                      shading="nearest", cmap=cmap, vmin=-0.5, vmax=len(present) - 0.5)
        for r, c in np.argwhere(np.vectorize(lambda v: bool(hatches.get(v)))(g)):  # the hatched labels hatched
            ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, hatch=hatches[g[r, c]], lw=0, color="0.3"))
        narrow = a.size == "one-column"  # two panels in a column: wrapped titles, every third tick
        ax.set_title(textwrap.fill(title, 26) if narrow else title, fontsize=9)
        every = 3 if narrow else 1
        ax.set_xticks(np.arange(len(xs))[::every], [f"{v:.3g}" for v in xs][::every], fontsize=7)
        ax.set_xlabel(axis_label(a.x, units, short))
    axes[0].set_yticks(np.arange(len(ys)), [f"{v:.3g}" for v in ys])
    axes[0].set_ylabel(axis_label(a.y, units, short))
    run = np.argwhere(ga != "")
    axes[0].plot(run[:, 1], run[:, 0], "k.", ms=3)
    for r, c in np.argwhere(wrong):
        axes[0].add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, ec="k", lw=1.5))
    legend_beside(axes[1], a, handles=[Patch(facecolor=cmap(code[lab]), edgecolor="0.35", linewidth=0.5, hatch=hatches.get(lab), label=lab)
                            for lab in present] +
                   [Rectangle((0, 0), 1, 1, fill=False, ec="k", lw=1.5, label="filled wrong")],
                   fontsize=8, ncol=1)
    print(f"{WHO}: adaptive {na} runs, full {nf} runs ({100 * (1 - na / nf):.0f} % saved); "
          f"{int(wrong.sum())} of {wrong.size} cells filled wrong")
    for r, c in np.argwhere(wrong):
        print(f"{WHO}:   ({a.x}, {a.y}) = ({xs[c]:.3g}, {ys[r]:.3g}): filled {fa[r, c]}, full grid {gf[r, c]}")
    save_figure(fig, a, WHO)


if __name__ == "__main__":
    main()
