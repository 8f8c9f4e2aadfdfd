#!/usr/bin/python3
"""Pictures of the isolated wheel, as the paper's bifurcation figures.

    scripts/plot_wheel.py portrait PORTRAIT.csv -o PICTURE.png     # from `snakesweep wheel portrait`
    scripts/plot_wheel.py diagram DIAGRAM.csv -o PICTURE.png       # from `snakesweep wheel bifurcations -o`

Portrait: the (phi, omega) projection: sample trajectories (violet), unstable manifolds of the
saddles (blue), stable cycles (red), saddles (black) and stable fixpoints (green).
Diagram: mean omega and the omega range of the cycles against k, stable branches solid,
unstable dashed; stationary states (omega = 0) stable in green, unstable in grey.
PNG or SVG by the output's suffix. Prints the picture's number of distinct colours. Exit
status 2 for bad input (a file that is not the table of the command named).
"""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import add_figure_options, fail, save_figure, subplots  # noqa: E402

WHO = "plot_wheel"
# The columns each table must have, and the command that writes it.
NEEDS = {"portrait": ({"curve", "kind", "phi", "omega"}, "snakesweep wheel portrait -o"),
         "diagram": ({"branch", "kind", "k", "stable", "mean_omega", "omega_min", "omega_max"},
                     "snakesweep wheel bifurcations -o")}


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
    number = {"curve", "phi", "omega", "k", "mean_omega", "omega_min", "omega_max"} & columns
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
    ax.set_title(title, fontsize=9)
    save_figure(fig, a, WHO, dpi=110)


def diagram(rows, a, title):
    fig, ax = subplots(a, (8, 5))
    branches = defaultdict(list)
    for r in rows:
        branches[r["branch"]].append(r)
    for name, rs in branches.items():
        if name.startswith("fixpoint"):
            ks = [float(r["k"]) for r in rs]
            st = [r["stable"] == "1" for r in rs]
            ax.scatter(ks, [0.0] * len(ks), s=4, c=["tab:green" if s else "lightgrey" for s in st])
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
    ax.set_xlabel("k")
    ax.set_ylabel(r"$\omega$ (mean: thick; range: thin)")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(title, fontsize=9)
    save_figure(fig, a, WHO, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["portrait", "diagram"])
    p.add_argument("file")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    title, rows = read(a.file, a.what)
    (portrait if a.what == "portrait" else diagram)(rows, a, title)


if __name__ == "__main__":
    main()
