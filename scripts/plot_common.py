"""Shared by the plotting scripts: read a table that a snakesweep command wrote, save a
matplotlib figure and say how many distinct colours it has (the scripts' tests check that a
picture is not blank)."""
import os
import sys

import numpy as np

# Print-ready defaults of every figure: TrueType (Type 42) fonts in PDF and PostScript, not Type 3.
import matplotlib  # noqa: E402

matplotlib.rcParams["pdf.fonttype"] = 42
matplotlib.rcParams["ps.fonttype"] = 42

# Figure widths for a paper, in inches: one column and the full page of a two-column journal
# (APS, IEEE, Elsevier: 3.4 and 7.0 in); "screen" is the size each script draws for reading on
# a screen. The height keeps the script's own aspect ratio.
WIDTHS = {"one-column": 3.4, "two-column": 7.0}
FORMATS = ("png", "svg", "pdf")


def add_figure_options(p):
    """--format and --size, the same for every figure script."""
    p.add_argument("--format", choices=FORMATS, help="file format (default: the suffix of -o, else png)")
    p.add_argument("--size", choices=["screen", *WIDTHS], default="screen",
                   help="screen (default), or a paper's one-column (3.4 in) or two-column (7 in) width "
                        "with fonts for print (PNG is 300 dpi at every size)")


def subplots(a, screen, *args, paper_aspect=None, **kw):
    """plt.subplots at the size --size asks for: `screen` (width, height in inches) as it is,
    or scaled to a paper's column width with print fonts (8 pt, thinner lines), `paper_aspect`
    (height / width) if given (room for a legend under the axes), else the screen's."""
    import matplotlib.pyplot as plt

    size = getattr(a, "size", "screen")
    if size == "screen":
        return plt.subplots(*args, figsize=screen, **kw)
    w = WIDTHS[size]
    if paper_aspect is not None:
        screen = (1.0, paper_aspect)
    plt.rcParams.update({"font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "xtick.labelsize": 7,
                         "ytick.labelsize": 7, "legend.fontsize": 7, "lines.linewidth": 1.0, "axes.linewidth": 0.6})
    return plt.subplots(*args, figsize=(w, w * screen[1] / screen[0]), **kw)


def legend_beside(ax, a=None, under=None, **kw):
    """A legend outside the axes, never over the data (the layout test checks it): to their right,
    or under them in a paper's narrow column (--size one-column) or where `under` says so (a colour
    bar holds the right)."""
    if under is None:
        under = getattr(a, "size", "screen") == "one-column"
    if under:
        kw.setdefault("ncol", 2)
        leg = ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.32), borderaxespad=0, **kw)
        leg._snakesweep_under = True  # put under the x label and ticks once the layout is known
        return leg
    return ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0, **kw)


def place_legends_under(fig):
    """Moves each legend that legend_beside put under its axes to just below the axes' x label
    and tick labels, as they lie now (a short axes has them lower in its own coordinates than
    a tall one)."""
    from matplotlib.legend import Legend

    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        for leg in [c for c in ax.get_children() if isinstance(c, Legend) and getattr(c, "_snakesweep_under", False)]:
            leg.set_in_layout(False)
            tb = ax.get_tightbbox(renderer)
            leg.set_in_layout(True)
            below = (tb.y0 - ax.bbox.y0) / ax.bbox.height
            leg.set_bbox_to_anchor((0.5, min(below, 0.0) - 6.0 / ax.bbox.height), transform=ax.transAxes)


def tight_layout(fig):
    """fig.tight_layout(), with the legends under their axes placed below the x labels (twice:
    the layout makes room for a legend where it is, then the legend moves to the room)."""
    fig.tight_layout()
    for _ in range(2):
        place_legends_under(fig)
        fig.tight_layout()
    place_legends_under(fig)


def title_width(a):
    """Characters per line of a title at the figure's size (one column is narrow)."""
    return {"one-column": 38, "two-column": 80}.get(getattr(a, "size", "screen"), 100)


def figure_format(path, fmt, who):
    """The format to write `path` in: --format if given, else the name's suffix (.png, .svg,
    .pdf), else png for a name without one. A suffix of another format (.jpg) is refused, as is
    one that --format contradicts."""
    suffix = os.path.splitext(path)[1].lower().lstrip(".")
    if suffix in FORMATS:
        if fmt and fmt != suffix:
            fail(who, f"{path}: the name says {suffix}, --format says {fmt}")
        return suffix
    if suffix and not fmt:
        fail(who, f"{path}: the picture must be a .png, .svg or .pdf (or name its format with --format)")
    return fmt or "png"


def save_figure(fig, a, who, dpi=300, path=None):
    """Saves `fig` to -o (or `path`) in the format --format asks for, PNG at 300 dpi (print); prints
    and returns its number of distinct colours (save_and_count)."""
    path = path or a.output
    fmt = figure_format(path, getattr(a, "format", None), who)
    return save_and_count(fig, path, who, dpi=dpi, fmt=fmt)


def command_flags(command_line):
    """{flag: value} of a command line's "--flag value" pairs (a flag without a value: "")."""
    words = command_line.split()
    flags = {}
    for i, w in enumerate(words):
        if w.startswith("--"):
            flags[w[2:]] = words[i + 1] if i + 1 < len(words) and not words[i + 1].startswith("--") else ""
    return flags


def train_text(flags):
    """'5 cars, a = 1, k = 2 N' of a command line's flags (the parameters it names)."""
    parts = [f"{flags['cars']} cars"] if "cars" in flags else []
    parts += [f"a = {flags['a']}"] if "a" in flags else []
    parts += [f"k = {flags['k']} N"] if "k" in flags else []
    return ", ".join(parts)


def read_tsv(path, who, looks_right, what):
    """The comment lines (without '#'), the header and the rows of a TSV table; exits with
    status 2 and one line if it cannot be read or looks_right(header) is false."""
    try:
        with open(path) as f:
            lines = [line.rstrip("\n") for line in f]
    except OSError as e:
        sys.stderr.write(f"{who}: cannot read {path}: {e.strerror}\n")
        sys.exit(2)
    except UnicodeDecodeError:
        sys.stderr.write(f"{who}: {path} is not {what} (not text)\n")
        sys.exit(2)
    comments = [line[1:].strip() for line in lines if line.startswith("#")]
    rows = [line.split("\t") for line in lines if line and not line.startswith("#")]
    if not rows or not looks_right(rows[0]):
        sys.stderr.write(f"{who}: {path} is not {what}\n")
        sys.exit(2)
    return comments, rows[0], rows[1:]


def table_number(text):
    """A number cell of a snakesweep table (kc's TSV): "nan" or "" where there is none (the
    tables of 2026-12-24 and before wrote "null")."""
    return float("nan") if text in ("", "null") else float(text)


def save_and_count(fig, path, who, dpi=120, fmt=None):
    """Saves `fig` to `path` (in `fmt`, else by its suffix) and prints "who: path: N distinct colours"."""
    tight_layout(fig)
    try:
        fig.savefig(path, dpi=dpi, format=fmt)
    except OSError as e:  # a failed write: exit status 1, as the program's own
        sys.stderr.write(f"{who}: cannot write {path}: {e.strerror or e}\n")
        sys.exit(1)
    fig.canvas.draw()
    rgb = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].astype(np.uint32)
    # one 24-bit key per pixel: a 1-D unique, several times faster than unique rows
    n = len(np.unique((rgb[:, :, 0] << 16) | (rgb[:, :, 1] << 8) | rgb[:, :, 2]))
    print(f"{who}: {path}: {n} distinct colours")
    problems = layout_problems(fig)
    for p in problems:
        print(f"{who}: {path}: layout: {p}")
    if problems and os.environ.get("SNAKESWEEP_FIGURE_CHECK"):
        sys.exit(3)  # the layout test (tests/scripts/test_plot_scripts.cpp) asks for a clean figure
    return n


def layout_problems(fig):
    """What a reader would see cut or covered (empty list if nothing), from matplotlib's own
    extents after drawing: an axes' drawn texts (title, labels, tick labels, its legend)
    reaching outside the figure, or a legend inside an axes covering plotted data (its lines'
    points)."""
    from matplotlib.legend import Legend

    renderer = fig.canvas.get_renderer()
    box = fig.bbox
    out = []
    for n, ax in enumerate(fig.axes):
        tb = ax.get_tightbbox(renderer)
        if tb is None:
            continue
        over = max(box.x0 - tb.x0, box.y0 - tb.y0, tb.x1 - box.x1, tb.y1 - box.y1)
        if over > 1:
            what = ax.get_title() or ax.get_xlabel() or ax.get_ylabel() or f"axes {n}"
            out.append(f"axes {n} ({what[:40]!r}): its texts reach {over:.0f} px outside the figure")
        for leg in [c for c in ax.get_children() if isinstance(c, Legend)]:
            lb = leg.get_window_extent(renderer)
            for other in fig.axes:  # a legend over a label, a title or tick labels
                texts = [other.xaxis.label, other.yaxis.label, other.title]
                for axis in (other.xaxis, other.yaxis):  # the tick labels drawn: ticks within the view
                    lo, hi = sorted(axis.get_view_interval())
                    texts += [lab for tick in axis.get_major_ticks() if lo <= tick.get_loc() <= hi
                              for lab in (tick.label1, tick.label2) if lab.get_visible()]
                hit = [t for t in texts if t.get_text() and t.get_visible() and lb.overlaps(t.get_window_extent(renderer))]
                if hit:
                    out.append(f"axes {n}: the legend covers the text {hit[0].get_text()[:30]!r}")
                    break
            if not ax.bbox.overlaps(lb):
                continue  # beside, above or under the axes
            for line in ax.get_lines():
                if not line.get_visible() or not len(line.get_xdata()):
                    continue
                xy = ax.transData.transform(np.column_stack([np.asarray(line.get_xdata(), float),
                                                             np.asarray(line.get_ydata(), float)]))
                xy = xy[np.isfinite(xy).all(axis=1)]
                inside = int(((xy[:, 0] > lb.x0) & (xy[:, 0] < lb.x1) & (xy[:, 1] > lb.y0) & (xy[:, 1] < lb.y1)).sum())
                if inside > 0:
                    out.append(f"axes {n}: the legend covers {inside} points of {line.get_label()[:30]!r}")
                    break
    return out


def import_snakesweep(who):
    """The snakesweep Python module (the program's own reader of sweep files): from PYTHONPATH,
    else from the build directory beside the scripts ($BUILD_DIR or build/, as scripts/test.sh
    and scripts/demo.sh build it). Exits with status 2 and one line if it is not built."""
    try:
        import snakesweep
        return snakesweep
    except ImportError:
        pass
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for build in filter(None, [os.environ.get("BUILD_DIR"), "build"]):
        path = os.path.join(build if os.path.isabs(build) else os.path.join(repo, build), "python")
        if os.path.isdir(os.path.join(path, "snakesweep")):
            sys.path.insert(0, path)
            try:
                import snakesweep
                return snakesweep
            except ImportError:
                sys.path.remove(path)
    fail(who, "the snakesweep Python module is not built (bash scripts/test.sh or scripts/demo.sh builds it; "
              "or set PYTHONPATH=BUILD/python)")


def open_sweep(path, who):
    """A snakesweep file opened with the program's reader (snakesweep.open: either format,
    every object checked); exits with status 2 and one line if it is missing or not a
    snakesweep file."""
    snakesweep = import_snakesweep(who)
    try:
        return snakesweep.open(path)
    except (OSError, ValueError) as e:
        fail(who, f"cannot read {path}: {e}")


def summary_records(sweep):
    """The sweep's /summary as a numpy record array (text columns as str), read without pandas."""
    return sweep.records


def label_colours(who):
    """{label: colour} of the program's label table (snakesweep keys --labels), in physical order."""
    return {lab["name"]: lab["colour"] for lab in import_snakesweep(who).labels()}


def label_hatches(who):
    """{label: matplotlib hatch} of the labels the table hatches (irregular: chaos not shown)."""
    return {lab["name"]: lab["hatch"] for lab in import_snakesweep(who).labels() if lab["hatch"]}


def run_id_of(text, who):
    """A run id as --run gives it ("000007" or "7") as an int."""
    try:
        return int(text)
    except (TypeError, ValueError):
        fail(who, f"--run: expected a run id (e.g. 000007), got {text!r}")


def fail(who, message):
    """One line on stderr and exit status 2 (bad input)."""
    sys.stderr.write(f"{who}: {message}\n")
    sys.exit(2)


def nearest_fill(grid, missing):
    """A copy of `grid` in which every cell where `missing` is true takes the value of the
    nearest cell that is not (city-block distance in cells): how the cells an adaptive sweep
    did not run are drawn."""
    done = np.argwhere(~missing)
    out = grid.copy()
    for r, c in np.argwhere(missing):
        d = np.abs(done[:, 0] - r) + np.abs(done[:, 1] - c)
        b = done[np.argmin(d)]
        out[r, c] = grid[b[0], b[1]]
    return out


def adaptive_cells(sweep, x, y):
    """The cells an adaptive sweep kept (/grid/adaptive_cells, sweeps/run/adaptive.hpp: read by
    snakesweep.open from either format) as (row0, row1, col0, col1) over the diagram's grid
    (rows: y's grid, columns: x's), or None for a file without them (written before
    2026-12-24) or drawn over other axes."""
    cells, axes = sweep.adaptive_cells, list(sweep.cell_axes)
    if cells is None or len(axes) != 2 or set(axes) != {x, y}:
        return None
    return [(int(i0), int(i1), int(j0), int(j1)) if axes[0] == y else (int(j0), int(j1), int(i0), int(i1))
            for i0, i1, j0, j1 in cells]


def cell_fill(grid, missing, cells, labels):
    """A copy of `grid` in which every point where `missing` is true takes the value of the
    adaptive cell that holds it (adaptive_cells): with `labels` (a grid of label codes) the
    code its four corners share, NaN where they do not (the file labelled anew since); else
    (a number) its nearest corner's. A point outside every cell stays NaN."""
    out = grid.copy()
    for r, c in np.argwhere(missing):
        out[r, c] = np.nan
        for r0, r1, c0, c1 in cells:
            if not (r0 <= r <= r1 and c0 <= c <= c1):
                continue
            corners = [grid[rr, cc] for rr in (r0, r1) for cc in (c0, c1)]
            if labels:
                if all(np.isfinite(v) and v == corners[0] for v in corners):
                    out[r, c] = corners[0]
                    break
            else:
                rr = r0 if r - r0 <= r1 - r else r1
                cc = c0 if c - c0 <= c1 - c else c1
                out[r, c] = grid[rr, cc]
                break
    return out


def read_run_poses(path, run, who):
    """One run with the poses of its cars: (run id as "000007", dict with t, pose (T x 3 cars),
    box_pose (T x 3 boxes, or None), omega0 (the head car's left wheel), attrs, tables (walls,
    boxes, ramps, cars: numpy arrays, their field names in columns), label ("" unless the file
    is labelled)). Exits with status 2 and one line if the file has no such run, or the run no
    pose dataset or no samples."""
    sweep = open_sweep(path, who)
    if not len(sweep.runs):
        fail(who, f"{path} has no runs")
    rid = run_id_of(run, who) if run else sorted(sweep.runs)[0]
    if rid not in sweep.runs:
        fail(who, f"{path} has no run {rid:06d}")
    rec = sweep.runs[rid]
    g = rec.arrays
    if "pose" not in g:
        fail(who, f"{path}: run {rid:06d} has no pose dataset (a sweep's record key leaves it out, or an older "
                  "snakesweep wrote it: simulate it again)")
    r = {"t": g["t"], "pose": g["pose"].astype(float), "omega0": g["omega"][:, 0].astype(float),
         "box_pose": g["box_pose"].astype(float) if "box_pose" in g else None, "attrs": dict(rec.attrs),
         "tables": {n: (g[n], rec.columns[n]) for n in ("walls", "boxes", "ramps", "cars") if n in g},
         "label": str(rec.labels.get("label", ""))}
    if len(r["t"]) == 0 or r["pose"].shape[1] == 0:
        fail(who, f"{path}: run {rid:06d} has no samples")
    return f"{rid:06d}", r


def per_car(r, field, cars):
    """A car field of a run, one value per car (its cars table; a file without one: the shared value)."""
    table = r.get("tables", {}).get("cars")
    if table is not None and field in table[1] and len(table[0]) == cars:
        return [float(v) for v in table[0][:, table[1].index(field)]]
    return [float(r["attrs"][field])] * cars


def objects(r, key):
    """The walls, boxes or ramps of a run ("walls", "boxes", "ramps"): one list of numbers each,
    in the order of their fields (the table's columns; snakesweep keys lists them)."""
    table = r.get("tables", {}).get(key)
    return [] if table is None else [[float(v) for v in row] for row in table[0]]


def ground_height(r, x, y):
    """Height of the ground above the plane z = 0 at (x, y) (arrays): the highest of 0 and every
    ramp's plane (x, y, angle, grade: z = grade ((x, y) - foot) . (cos angle, sin angle))."""
    h = np.zeros(np.broadcast(x, y).shape)
    for rx, ry, angle, grade in objects(r, "ramps"):
        h = np.maximum(h, grade * ((x - rx) * np.cos(angle) + (y - ry) * np.sin(angle)))
    return h


def draw_ramps(ax, r):
    """Shades the ground's height over the axes' current extent (ramps; nothing without) and
    draws each ramp's foot line dashed. Call after the extent is set."""
    ramps = objects(r, "ramps")
    if not ramps:
        return
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    mx, my = 0.5 * (x1 - x0), 0.5 * (y1 - y0)  # beyond the extent: the colour bar may widen it
    gx, gy = np.meshgrid(np.linspace(x0 - mx, x1 + mx, 300), np.linspace(y0 - my, y1 + my, 300))
    h = ground_height(r, gx, gy)
    inside = (gx >= x0) & (gx <= x1) & (gy >= y0) & (gy <= y1)
    top = h[inside].max() if inside.any() else 0.0  # the colours span the heights in view
    if top > 0:
        cs = ax.contourf(gx, gy, h, levels=np.linspace(0, top, 11), extend="max", cmap="Greens", alpha=0.5, zorder=0)
        ax.figure.colorbar(cs, ax=ax, shrink=0.8, label="ground height [m]")
    for rx, ry, angle, grade in ramps:
        c, s = np.cos(angle), np.sin(angle)
        span = np.hypot(x1 - x0, y1 - y0)
        ax.plot([rx - s * span, rx + s * span], [ry + c * span, ry - c * span], ls="--", lw=0.8, color="#2e7d32",
                zorder=1)
        ax.annotate("", xy=(rx + 0.3 * c, ry + 0.3 * s), xytext=(rx, ry), arrowprops=dict(arrowstyle="->", color="#2e7d32"))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)


def rectangle(x, y, angle, length, width):
    """Corners of a length x width rectangle centred at (x, y), its length along `angle`."""
    c, s = np.cos(angle), np.sin(angle)
    corners = [(-length / 2, -width / 2), (length / 2, -width / 2), (length / 2, width / 2), (-length / 2, width / 2)]
    return [(x + c * u - s * v, y + s * u + c * v) for u, v in corners]
