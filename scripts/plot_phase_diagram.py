#!/usr/bin/python3
"""Phase diagram of a sweep over two swept parameters, from the /summary table of a snakesweep
HDF5 file: each run's label in a fixed colour per mode with a legend (or, with --value, a
summary column on a colour scale), optional contours of a column, k_c marked from a table of
`snakesweep kc --vary`, diverged runs crossed. An adaptive sweep ([adaptive], docs/adaptive.md)
is drawn on its full grid: a cell not run gets the label (or value) of the nearest run, and
the runs are dotted. An ensemble (seed swept: several runs per cell) is drawn by each cell's
majority label with its share written where it is below 100 % (--value: the cell's mean), or
with --ensemble as stacked cells: a band per label as wide as its share. The axes are true
ones: each cell between the midpoints of its neighbours' values, a log axis (geometric
midpoints) where the values are log-spaced; labelled by the parameters' short names and units.

    scripts/plot_phase_diagram.py OUT.h5 [--x k] [--y a] [--value COLUMN] [--contour mean_abs_omega]
                                  [--kc kc_a.tsv] [--ensemble] [--title T] [--xlabel X] [--ylabel Y] -o PICTURE.png
                                  [--format png|svg|pdf] [--size screen|one-column|two-column]

Prints the picture's number of distinct colours. Exit status 2 for bad input.
"""
import argparse
import textwrap
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from plot_common import (add_figure_options, adaptive_cells, cell_fill, fail, import_snakesweep, label_colours, label_hatches, legend_beside, nearest_fill, open_sweep, read_tsv,  # noqa: E402
                         save_figure, subplots, summary_records, table_number)

WHO = "plot_phase_diagram"


def dark(colour):
    """True for a colour on which black text is hard to read (relative luminance below 0.3)."""
    from matplotlib.colors import to_rgb

    r, g, b = (c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in to_rgb(colour))
    return 0.2126 * r + 0.7152 * g + 0.0722 * b < 0.3


def text(column):
    return [v.decode() if isinstance(v, bytes) else str(v) for v in column]


def spacing(values):
    """'linear' or 'log' where the values are evenly spaced on that scale, else 'uneven' (drawn on
    a linear axis, its cells as wide as the gaps between the values)."""
    v = np.asarray(values, dtype=float)
    if len(v) < 3:
        return "linear"
    d = np.diff(v)
    if np.allclose(d, d[0], rtol=1e-6, atol=1e-12 * max(1.0, abs(v).max())):
        return "linear"
    if (v > 0).all():
        r = np.diff(np.log(v))
        if np.allclose(r, r[0], rtol=1e-6):
            return "log"
    return "uneven"


def axis_label(name, units, labels):
    """'rod constant k [N]': the parameter's short name from the program's table (snakesweep
    keys: label) with its units (none for a dimensionless one)."""
    u = units.get(name, "")
    return labels.get(name, name) + (f" [{u}]" if u and u != "1" else "")


def edges(values):
    """The cell edges of an axis whose cells are centred on `values` (increasing): midpoints on a
    log scale where the values are log-spaced (geometric midpoints), else arithmetic ones; the
    outer edges half a step beyond the first and last value."""
    v = np.asarray(values, dtype=float)
    if len(v) == 1:
        return np.array([v[0] * 0.9, v[0] * 1.1]) if spacing(v) == "log" and v[0] > 0 else np.array([v[0] - 0.5, v[0] + 0.5])
    if spacing(v) == "log":
        lv = np.log(v)
        mid = 0.5 * (lv[1:] + lv[:-1])
        return np.exp(np.concatenate([[lv[0] - (mid[0] - lv[0])], mid, [lv[-1] + (lv[-1] - mid[-1])]]))
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def connected(segments):
    """The segments grouped into pieces that touch end to end (in their order within a piece)."""
    parent = list(range(len(segments)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    first = {}
    for i, seg in enumerate(segments):
        for end in seg:
            j = first.setdefault(tuple(end), i)
            parent[root(i)] = root(j)
    pieces = defaultdict(list)
    for i, seg in enumerate(segments):
        pieces[root(i)].append(seg)
    return list(pieces.values())


def cell_contours(ax, xe, ye, grid, levels=None):
    """Contour lines of a per-cell quantity along the cells' edges: for each level, the edges
    between two neighbouring cells of which one is below it and the other not (matplotlib's
    contour interpolates between the cells' centres and cuts diagonally through cells that hold
    one value each). Levels on the same edges are drawn once; each piece of a line is labelled
    at its middle edge. Returns the levels drawn."""
    from matplotlib.collections import LineCollection
    from matplotlib.ticker import MaxNLocator

    finite = grid[np.isfinite(grid)]
    if finite.size == 0 or finite.min() == finite.max():
        return []
    if levels is None:
        levels = [v for v in MaxNLocator(nbins=5).tick_values(finite.min(), finite.max()) if finite.min() < v <= finite.max()]
    lines = []  # (levels, segments): levels whose lines fall on the same edges drawn once
    for level in levels:
        segments = []
        below = grid < level
        both = np.isfinite(grid)
        for cy in range(grid.shape[0]):
            for cx in range(grid.shape[1]):
                if not both[cy, cx]:
                    continue
                if cx + 1 < grid.shape[1] and both[cy, cx + 1] and below[cy, cx] != below[cy, cx + 1]:
                    segments.append([(xe[cx + 1], ye[cy]), (xe[cx + 1], ye[cy + 1])])
                if cy + 1 < grid.shape[0] and both[cy + 1, cx] and below[cy, cx] != below[cy + 1, cx]:
                    segments.append([(xe[cx], ye[cy + 1]), (xe[cx + 1], ye[cy + 1])])
        if not segments:
            continue
        if lines and lines[-1][1] == segments:  # a jump between cells that crosses several levels
            lines[-1][0].append(level)
        else:
            lines.append(([level], segments))
    for group, segments in lines:
        ax.add_collection(LineCollection(segments, colors="k", linewidths=1.2, zorder=3))
        for piece in connected(segments):  # each separate piece of a line labelled
            (x0, y0), (x1, y1) = piece[len(piece) // 2]
            # the middle of the edge (a geometric mean on a log axis lands it visibly mid-edge too)
            mid = (np.sqrt(x0 * x1) if ax.get_xscale() == "log" else 0.5 * (x0 + x1),
                   np.sqrt(y0 * y1) if ax.get_yscale() == "log" else 0.5 * (y0 + y1))
            ax.text(mid[0], mid[1], ", ".join(f"{v:g}" for v in group), fontsize="x-small", ha="center", va="center",
                    zorder=4, bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.85))
    return [v for group, _ in lines for v in group]


def draw_stacked(ax, cells, labels, present, colours, xe, ye):
    """Each cell as bands side by side, one per label present in it, as wide as its share of the
    cell (cells between the edges xe, ye)."""
    for (cy, cx), members in cells.items():
        left, width = xe[cx], xe[cx + 1] - xe[cx]
        for lab, colour in zip(present, colours):
            share = sum(labels[n] == lab for n in members) / len(members)
            if share > 0:
                ax.add_patch(Rectangle((left, ye[cy]), share * width, ye[cy + 1] - ye[cy], facecolor=colour, edgecolor="none"))
                left += share * width
        ax.add_patch(Rectangle((xe[cx], ye[cy]), width, ye[cy + 1] - ye[cy], facecolor="none", edgecolor="white", lw=1))
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--x", help="parameter on the x axis (default: the last swept one)")
    p.add_argument("--y", help="parameter on the y axis (default: the one before it)")
    p.add_argument("--value", help="colour by this summary column instead of the label")
    p.add_argument("--contour", help="summary column drawn as contour lines (e.g. mean_abs_omega)")
    p.add_argument("--kc", help="table of snakesweep kc --vary Y=... : k_c(start) and k_c(cycle) marked (x must be k)")
    p.add_argument("--ensemble", action="store_true",
                   help="an ensemble's cells as stacked bands, one per label as wide as its share")
    p.add_argument("--title", help="the figure's title (default: the config's name and what is drawn)")
    p.add_argument("--xlabel", help="the x axis' label (default: the parameter's short name and units)")
    p.add_argument("--ylabel", help="the y axis' label")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    sweep = open_sweep(a.file, WHO)  # snakesweep.open: the program's reader, either format
    s = summary_records(sweep)
    swept = sweep.swept
    units = sweep.units
    short = {k["name"]: k["label"] for k in import_snakesweep(WHO).keys()}  # the program's short names
    name = str(sweep.attrs.get("config_name", ""))
    if len(s) == 0:
        fail(WHO, f"{a.file}: the summary table is empty (no finished run)")
    axes = [v for v in swept if v != "seed"]  # an ensemble's seed makes up the cells, it is no axis
    x = a.x or (axes[-1] if axes else "k")
    y = a.y or (axes[-2] if len(axes) > 1 else "a")
    by_label = a.value is None and "label" in s.dtype.names
    value = a.value or ("mean_abs_omega" if not by_label else None)
    for col in [c for c in (x, y, value, a.contour) if c]:
        if col not in s.dtype.names:
            fail(WHO, f"no column '{col}' in /summary of {a.file}")
    # an adaptive sweep is drawn on its whole grid (its values: /grid), any other on its runs' values
    adaptive = "adaptive_levels" in sweep.attrs and x in sweep.grid and y in sweep.grid
    xs, ys = (np.asarray(sweep.grid[x]), np.asarray(sweep.grid[y])) if adaptive else (np.unique(s[x]), np.unique(s[y]))
    ix = {v: i for i, v in enumerate(xs)}
    iy = {v: i for i, v in enumerate(ys)}
    if not (np.all(np.diff(xs) > 0) and np.all(np.diff(ys) > 0)):
        fail(WHO, f"{a.file}: the grid of {x} or {y} is not increasing: no axis to draw it on")
    xe, ye = edges(xs), edges(ys)  # a true axis: cells between midpoints (geometric where log-spaced)

    kept = adaptive_cells(sweep, x, y) if adaptive else None

    def filled(grid, labels=False):
        # an adaptive sweep: a point not run takes the value of the cell that holds it (its
        # corners' label); a file from before the cells were stored: its nearest run's value
        if not adaptive:
            return grid
        if kept is not None:
            return cell_fill(grid, ~np.isfinite(grid), kept, labels)
        return nearest_fill(grid, ~np.isfinite(grid))

    # The runs of each cell: one, or an ensemble's members (seed swept) -- other swept axes
    # not drawn are taken together too (the title says how many runs a cell holds).
    cells = defaultdict(list)
    for n, row in enumerate(s):
        cells[(iy[row[y]], ix[row[x]])].append(n)
    per_cell = max(len(m) for m in cells.values())

    def cell_means(column):  # per cell the mean of its runs' values (NaN left out; NaN if none)
        grid = np.full((len(ys), len(xs)), np.nan)
        for (cy, cx), members in cells.items():
            v = np.array([s[column][n] for n in members], dtype=float)
            grid[cy, cx] = np.nanmean(v) if np.isfinite(v).any() else np.nan
        return grid

    if a.ensemble and per_cell == 1:
        fail(WHO, f"--ensemble: every cell of {a.file} has one run (an ensemble sweeps seed, and seed is no axis of the diagram)")
    paper = a.size != "screen"
    fig, ax = subplots(a, (7.5, 5) if not paper else (4, 4))
    handles = []
    status = text(s["status"])
    if by_label:
        label_colour = label_colours(WHO)  # the program's label table (snakesweep keys --labels)
        hatches = label_hatches(WHO)
        labels = text(s["label"])
        present = [lab for lab in label_colour if lab in labels] + sorted(set(labels) - set(label_colour))
        code = {lab: i for i, lab in enumerate(present)}
        colours = [label_colour.get(lab, "#999999") for lab in present]
        if a.ensemble:
            draw_stacked(ax, cells, labels, present, colours, xe, ye)
        else:
            grid = np.full((len(ys), len(xs)), np.nan)
            for (cy, cx), members in cells.items():  # the majority (ties: the label first in physical order)
                counts = [sum(labels[n] == lab for n in members) for lab in present]
                best = int(np.argmax(counts))
                grid[cy, cx] = best
                if counts[best] < len(members):
                    ax.text(xs[cx], ys[cy], f"{100 * counts[best] / len(members):.0f}%", ha="center", va="center",
                            fontsize="x-small", color="white" if dark(colours[best]) else "black")
            shown = filled(grid, labels=True)
            ax.pcolormesh(xe, ye, shown, shading="flat", cmap=ListedColormap(colours), vmin=-0.5, vmax=len(present) - 0.5)
            for cy, cx in np.argwhere(np.isfinite(shown)):  # the hatched labels (irregular) hatched too
                hatch = hatches.get(present[int(shown[cy, cx])])
                if hatch:
                    ax.add_patch(Rectangle((xe[cx], ye[cy]), xe[cx + 1] - xe[cx], ye[cy + 1] - ye[cy], fill=False,
                                           hatch=hatch, lw=0, color="0.3"))
        # an edge on every patch: the lightest label (stationary) stays visible on the legend's white
        handles += [Patch(facecolor=c, edgecolor="0.35", linewidth=0.5, hatch=hatches.get(lab), label=lab)
                    for lab, c in zip(present, colours)]
    else:
        im = ax.pcolormesh(xe, ye, filled(cell_means(value)), shading="flat", cmap="viridis")
        fig.colorbar(im, ax=ax).set_label((f"{value} [{units.get(value, '')}]".replace(" [1]", "").replace(" []", "")) +
                                          (" (mean over the cell's runs)" if per_cell > 1 else ""))
    contour_grid = filled(cell_means(a.contour)) if a.contour and len(xs) > 1 and len(ys) > 1 else None
    if adaptive:
        ax.plot([r[x] for r in s], [r[y] for r in s], "k.", ms=3)
        handles.append(ax.plot([], [], "k.", ms=3, label=f"run ({len(s)} of {len(xs) * len(ys)})")[0])
    for row, st in zip(s, status):
        if st != "ok":
            ax.plot(row[x], row[y], "rx", ms=10)
    if a.kc:
        if x != "k":
            fail(WHO, "--kc needs k on the x axis")
        comments, header, body = read_tsv(a.kc, WHO, lambda h: h[1:3] == ["start_below", "start_above"],
                                          "a table of snakesweep kc")
        if header[0] != y:
            fail(WHO, f"--kc: the table varies {header[0]}, the diagram's y axis is {y}")

        yv = np.array([float(r[0]) for r in body])
        for cols, style, label in (((1, 2), "w-", "$k_c$(start)"), ((3, 4), "w--", "$k_c$(cycle)")):
            kc = np.array([0.5 * (table_number(r[cols[0]]) + table_number(r[cols[1]]))
                           for r in body])
            handles += ax.plot(kc, yv, style, lw=2, label=label)
    # true axes: log where the values are log-spaced, matplotlib's round ticks
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    for values, set_scale, axis in ((xs, ax.set_xscale, ax.xaxis), (ys, ax.set_yscale, ax.yaxis)):
        if spacing(values) == "log":
            set_scale("log")
            axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))  # 0.2, 0.5, 1, 2: round ticks within a decade
            axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            axis.set_minor_formatter(NullFormatter())
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    if contour_grid is not None:  # along the cells' edges, labelled at each level
        levels = cell_contours(ax, xe, ye, contour_grid)
        handles.append(ax.plot([], [], "k-", lw=1.2, label=axis_label(a.contour, units, {}) +
                               (f": {', '.join(f'{v:g}' for v in levels)}" if levels else ": constant, no line"))[0])
    # The legend: beside the axes on screen, unless a colour bar is there (then under them, where
    # it cannot cover the bar); under them in a paper's column.
    if handles:
        under = paper or not by_label
        legend_beside(ax, under=under, handles=handles, ncol=min(2, len(handles)) if under else 1,
                      facecolor="0.9", fontsize="small" if paper else 8)
    ax.set_xlabel(a.xlabel or axis_label(x, units, short), fontsize="medium" if paper else 9)
    ax.set_ylabel(a.ylabel or axis_label(y, units, short), fontsize="medium" if paper else 9)
    if per_cell > 1:
        what = "label shares" if a.ensemble else "majority label (its share where below 100 %)" if by_label else value
        runs = f"{per_cell} runs per cell" + (" (seeds)" if "seed" in swept else "")
    title = ((name + ": " if name else "") + ((what + ", " + runs) if per_cell > 1 else "modes" if by_label else value) +
             ("; x: diverged or failed" if any(st != "ok" for st in status) else "") +
             (("; cells not run: their cell's corners" if kept is not None else "; cells not run: nearest run")
              if adaptive else ""))
    ax.set_title(a.title if a.title is not None else textwrap.fill(title, 50 if paper else 90),
                 fontsize="medium" if paper else 9)
    save_figure(fig, a, WHO)


if __name__ == "__main__":
    main()
