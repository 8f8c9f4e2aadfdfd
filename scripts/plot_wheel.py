#!/usr/bin/python3
"""Pictures of the isolated wheel, as the paper's bifurcation figures.

    scripts/plot_wheel.py portrait PORTRAIT.csv -o PICTURE.png     # from `snakesweep wheel portrait`
    scripts/plot_wheel.py diagram DIAGRAM.csv -o PICTURE.png       # from `snakesweep wheel bifurcations -o`
    scripts/plot_wheel.py curves CURVES.csv -o PICTURE.png         # from `snakesweep wheel curves -o`

Portrait: the (phi, omega) projection: sample trajectories (violet), unstable manifolds of the
saddles (blue), stable cycles (red), saddles (black) and stable fixpoints (green).
Diagram: mean omega and the omega range of the cycles against k, stable branches solid,
unstable dashed, over the k range of the cycles found (with a margin); the rest line
(omega = 0) in green where a stable fixpoint exists.
Curves: the (a, k) plane with every curve, the codimension-two points, each phase region
shaded and named (as the paper's boxes), and the paper's two routes (a = 0.95 and 1.5) as
vertical lines.
PNG or SVG by the output's suffix. Prints the picture's number of distinct colours. Exit
status 2 for bad input (a file that is not the table of the command named).
"""
import argparse
import textwrap
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import add_figure_options, fail, legend_beside, save_figure, subplots, title_width  # noqa: E402

WHO = "plot_wheel"
# The columns each table must have, and the command that writes it.
NEEDS = {"portrait": ({"curve", "kind", "phi", "omega"}, "snakesweep wheel portrait -o"),
         "diagram": ({"branch", "kind", "k", "stable", "mean_omega", "omega_min", "omega_max"},
                     "snakesweep wheel bifurcations -o"),
         "curves": ({"kind", "name", "a", "k"}, "snakesweep wheel curves -o")}


def read(path, what):
    """The title (first comment line) and the rows of a table; exits with status 2 if it cannot
    be read, has no rows, lacks a column or a number does not parse."""
    try:
        with open(path) as f:
            lines = f.readlines()
    except (OSError, UnicodeDecodeError) as e:
        fail(WHO, f"cannot read {path}: {e}")
    title = lines[0].lstrip("# ").strip() if lines and lines[0].startswith("#") else path
    rows = list(csv.DictReader([ln for ln in lines if not ln.startswith("#")]))
    columns, command = NEEDS[what]
    if not rows or not columns <= set(rows[0].keys()):
        fail(WHO, f"{path} is not a table of `{command}` (it needs the columns {', '.join(sorted(columns))})")
    number = {"curve", "phi", "omega", "k", "mean_omega", "omega_min", "omega_max", "a"} & columns
    for n, r in enumerate(rows, 1):
        try:
            for c in number:
                float(r[c])
        except (TypeError, ValueError):
            fail(WHO, f"{path}: row {n}: {c} is not a number")
    return title, rows


def portrait(rows, a, title):
    curves = defaultdict(list)
    kinds = {}
    for r in rows:
        c = int(r["curve"])
        curves[c].append((float(r["phi"]), float(r["omega"])))
        kinds[c] = r["kind"]
    style = {"trajectory": ("tab:purple", 0.6, 0.7), "unstable_manifold": ("tab:blue", 1.2, 1.0),
             "rotating_cycle": ("tab:red", 2.0, 1.0), "librating_cycle": ("tab:red", 2.0, 1.0)}
    fig, ax = subplots(a, (8, 5))
    for c, pts in curves.items():
        kind = kinds[c]
        phi = [p[0] for p in pts]
        om = [p[1] for p in pts]
        if kind in style:
            col, lw, al = style[kind]
            ax.plot(phi, om, color=col, lw=lw, alpha=al)
        elif kind == "saddle":
            ax.plot(phi, om, "ko", ms=5)
        elif kind == "stable_fixpoint":
            ax.plot(phi, om, "o", color="tab:green", ms=6)
    ax.set_xlabel(r"$\varphi$")
    ax.set_ylabel(r"$\omega$")
    ax.set_xlim(-7, 13)
    ax.set_ylim(-15, 15)
    ax.set_title(textwrap.fill(title, title_width(a)), fontsize=9)
    save_figure(fig, a, WHO)


# The caption's line on units: the model's time unit and k are not the robot's seconds and newtons.
MODEL_UNITS = "Model units: time in units of tau/0.2 (0.25 s for the robot's tau = 0.05 s), k per model inertia (docs/wheel_theory.md)"


def k_range(branches):
    """The k axis of a diagram: the cycle branches found and the critical values where they
    end, with a margin (the rest line runs over the whole search, 0.01 .. 100 by default, which
    would push the cycles into a few per cent of the axis); the whole search if there is no cycle."""
    ks = [float(r["k"]) for name, rs in branches.items() if not name.startswith("fixpoint") for r in rs]
    if not ks:
        ks = [float(r["k"]) for rs in branches.values() for r in rs]
        return min(ks), max(ks), "the search"
    lo, hi = min(ks), max(ks)
    pad = 0.15 * (hi - lo) if hi > lo else 0.1 * hi
    return max(lo - pad, 0.0), hi + pad, "the cycles found"


def diagram(rows, a, title):
    fig, ax = subplots(a, (8, 6))
    branches = defaultdict(list)
    for r in rows:
        branches[r["branch"]].append(r)
    lo, hi, source = k_range(branches)
    stable_rest = set()  # the ks in view where some fixpoint (omega = 0) is stable
    for name, rs in branches.items():
        if name.startswith("fixpoint"):
            stable_rest.update(float(r["k"]) for r in rs if r["stable"] == "1" and lo <= float(r["k"]) <= hi)
            continue
        for stable in (True, False):
            seg = [r for r in rs if (r["stable"] == "1") == stable]
            if not seg:
                continue
            k = [float(r["k"]) for r in seg]
            ls = "-" if stable else "--"
            col = "tab:red" if rs[0]["kind"] == "rotating" else "tab:blue"
            ax.plot(k, [float(r["mean_omega"]) for r in seg], ls, color=col, lw=1.5,
                    label=f"{rs[0]['kind']} cycle, {'stable' if stable else 'unstable'}: mean omega")
            ax.plot(k, [float(r["omega_max"]) for r in seg], ls, color=col, lw=0.7, alpha=0.6)
            ax.plot(k, [float(r["omega_min"]) for r in seg], ls, color=col, lw=0.7, alpha=0.6)
    # the rest states (omega = 0): a line where some fixpoint is stable (phi = 0 and pi are at
    # every k); the unstable ones lie on the same line and are not drawn apart
    if stable_rest:
        ks = sorted(stable_rest)
        ax.plot(ks, [0.0] * len(ks), color="tab:green", lw=3, alpha=0.5, zorder=1, solid_capstyle="butt",
                label="rest (omega = 0), stable")
    ax.set_xlim(lo, hi)
    print(f"{WHO}: k axis {lo:.3g} .. {hi:.3g} ({source})")
    ax.set_xlabel("k (model units, docs/wheel_theory.md)")
    ax.set_ylabel(r"$\omega$ (mean thick, range thin)")
    legend_beside(ax, a, fontsize=7, ncol=1)
    ax.set_title(textwrap.fill(title, title_width(a)), fontsize=9)
    save_figure(fig, a, WHO)


# Each curve: colour, line style and its plain name (the legend says what HB, SHE, ... are).
# het (a < 1) and HE (a > 1) are one connection across the pitchfork (docs/wheel_theory.md),
# drawn in one colour with their own styles.
CURVE_STYLE = {"HB": ("tab:blue", "-", "HB: Hopf of the x = 0 rest point"),
               "pitchfork": ("0.4", ":", "pitchfork a = 1: one rest point splits in three"),
               "het": ("tab:red", "-", "het: one-step heteroclinic, saddle pi/2 -> 3 pi/2 (a < 1)"),
               "SHE": ("tab:purple", "-.", "SHE: symmetric heteroclinic, saddle p1 -> pi - p1 (ends the swing)"),
               "HE": ("tab:red", (0, (5, 2)), "HE: heteroclinic, saddle p1 -> pi + p1 (a > 1)"),
               "SNC": ("tab:orange", (0, (1.5, 1.5)), "SNC: saddle-node (fold) of rotating cycles")}
PHASE = {"rest": ("#dddddd", "rest: omega -> 0"), "back-and-forth": ("#c6dbef", "omega != 0, zero mean"),
         "rotating": ("#fdd0a2", "omega != 0, non-zero mean"), "bistable rest/rotating": ("#e5c494", "rest or rotating")}


def curves_plot(rows, a, title):
    import numpy as np

    curves = defaultdict(list)
    for r in rows:
        if r["kind"] == "curve":
            curves[r["name"]].append((float(r["a"]), float(r["k"])))
    fig, ax = subplots(a, (10, 5.5), paper_aspect=1.45)
    ax.set_yscale("log")
    lo = min(p[0] for c in curves.values() for p in c)
    hi = max(p[0] for c in curves.values() for p in c)
    ks = [p[1] for n, c in curves.items() if n != "pitchfork" for p in c]
    kmin, kmax = 0.5 * min(ks), 2 * max(ks)

    def on(name, aa):  # the curve's k at each a (NaN outside it)
        c = sorted(curves.get(name, []))
        return np.interp(aa, [p[0] for p in c], [p[1] for p in c], left=np.nan, right=np.nan) if c else np.nan * aa

    below, above = np.linspace(lo, 1, 200), np.linspace(1, hi, 200)
    het, hb, she, he = on("het", below), on("HB", above), on("SHE", above), on("HE", above)
    shade = [(below, kmin, het, "rest"), (below, het, kmax, "rotating"), (above, kmin, hb, "rest"),
             (above, hb, she, "back-and-forth"), (above, she, he, "rest"), (above, he, kmax, "rotating")]
    for x, y0, y1, phase in shade:
        y0 = np.broadcast_to(y0, x.shape)
        y1 = np.broadcast_to(y1, x.shape)
        ok = np.isfinite(y0) & np.isfinite(y1)
        ax.fill_between(x[ok], y0[ok], y1[ok], color=PHASE[phase][0], lw=0)
    if "SNC" in curves:  # between the fold and the connection above it: both stable
        c = sorted(curves["SNC"])
        x = np.array([p[0] for p in c])
        top = np.where(x < 1, on("het", x), on("HE", x))
        ok = np.isfinite(top)
        ax.fill_between(x[ok], [p[1] for p, g in zip(c, ok) if g], top[ok], color=PHASE["bistable rest/rotating"][0], lw=0)
    for name, pts in curves.items():
        colour, style, label = CURVE_STYLE.get(name, ("k", "-", name))
        pts = sorted(pts) if name != "pitchfork" else [(1, kmin), (1, kmax)]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], linestyle=style, color=colour, lw=1.6, label=label)
    for r in rows:
        if r["kind"] == "point":
            ax.plot(float(r["a"]), float(r["k"]), "ko", ms=5)
            ax.annotate(r["name"], (float(r["a"]), float(r["k"])), xytext=(5, 5), textcoords="offset points", fontsize="x-small")
    for route in (0.95, 1.5):
        if lo <= route <= hi:
            ax.axvline(route, color="k", lw=0.8, ls="-.")
            ax.text(route, kmax * 0.8, f" route at a = {route:g}", fontsize="x-small", rotation=90, va="top")
    from matplotlib.patches import Patch

    handles, labels = ax.get_legend_handles_labels()
    handles += [Patch(color=c, label=t) for c, t in PHASE.values()]
    legend_beside(ax, a, handles=handles, fontsize="x-small", ncol=1)
    ax.set_xlim(lo, hi)
    ax.set_ylim(kmin, kmax)
    ax.set_xlabel("a (neuron gain)")
    ax.set_ylabel("k (rod constant, model units, log scale)")
    ax.set_title(textwrap.fill(title + ". " + MODEL_UNITS, title_width(a)), fontsize="small")
    save_figure(fig, a, WHO)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["portrait", "diagram", "curves"])
    p.add_argument("file")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    title, rows = read(a.file, a.what)
    {"portrait": portrait, "diagram": diagram, "curves": curves_plot}[a.what](rows, a, title)


if __name__ == "__main__":
    main()
