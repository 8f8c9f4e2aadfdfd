#!/usr/bin/python3
"""k_c against the slope's grade, from a continuation up the slope: the table that
`snakesweep continuation --parameter slope --vary k=... -o C.tsv` writes (the train climbing
from the flat, the grade raised step by step, its state carried). From rest no train climbs
(it rolls down first, docs/kc.md), so on a slope k_c is the continuation's: the smallest k that
climbs the grade when it arrives there climbing.

    scripts/kc_climb.py UP.tsv [DOWN.tsv] [--v-min 0.1] [--share 0.5] -o KC.tsv [--figure PICTURE.png]

On flat ground the train runs either way (some start head first and end up tail first), so
a ramp of grades towards +x climbs only for the cases that run towards +x at the first value.
DOWN.tsv, the same continuation with the grades negated (uphill towards -x), serves the
others: for each k the table in whose uphill direction the train runs at the first value.

Climbing at a grade: the centre of mass moves up the slope faster than --v-min (m/s) and
that is at least --share of its planar speed (not running across the slope; on the flat,
moving the uphill way is enough: a strongly snaking train has a small share there). For each k the
table gives the largest grade climbed without a break from the first value ("climbs_to"), the
grade at which the train was turned round ("turned_at", nan if it climbed them all) and the
uphill direction used (+x or -x); then, for each grade, k_c as the bracket (k_below, k_above]
with k_above the smallest k of the table that climbs it (nan: none does; k_below nan: the
smallest k does), and the larger ks that do not ("fail_above": the climb is not monotonic in k
where the snaking turns irregular). Prints the picture's number of distinct colours.
Exit status 2 for a file that is not such a table.
"""
import argparse
import math
import sys

from plot_common import add_figure_options, command_flags, read_tsv, train_text

WHO = "kc_climb"


def read_table(path):
    comments, header, body = read_tsv(path, WHO, lambda h: h[:3] == ["k", "slope", "leg"] and "v_slope" in h,
                                      "a table of snakesweep continuation --parameter slope --vary k=...")
    return comments, header, body


def climbs(header, body, v_min, share, sign=1.0):
    """{k: [(grade, climbing), ...]} of the way out, in ramp order; sign -1: uphill is -x (the
    grades and velocities of the table negated)."""
    iv, isp, ileg = header.index("v_slope"), header.index("speed"), header.index("leg")
    out = {}
    for r in body:
        if r[ileg] != "out":
            continue
        v, speed = sign * float(r[iv]), float(r[isp])
        grade = sign * float(r[1]) + 0.0
        # on the flat there is no slope to run across: moving the uphill way is enough
        out.setdefault(float(r[0]), []).append((grade, v > v_min and (grade == 0 or v >= share * speed)))
    return out


def first_velocity(header, body):
    """{k: velocity along +x at the first value of the way out}."""
    iv, ileg = header.index("v_slope"), header.index("leg")
    out = {}
    for r in body:
        if r[ileg] == "out" and float(r[0]) not in out:
            out[float(r[0])] = float(r[iv])
    return out


def summary(table):
    """{k: (climbs_to, turned_at)}: the last grade of the unbroken climbing run from the start."""
    out = {}
    for k, points in table.items():
        climbed, turned = math.nan, math.nan
        for grade, ok in points:
            if not ok:
                turned = grade
                break
            climbed = grade
        out[k] = (climbed, turned)
    return out


def kc_of_grade(per_k, grades):
    """For each grade: (k_below, k_above, [larger ks that fail]) with k_above the smallest k of
    the table that climbs it, k_below the next smaller k."""
    ks = sorted(per_k)
    rows = []
    for g in grades:
        ok = [not math.isnan(per_k[k][0]) and per_k[k][0] >= g - 1e-12 for k in ks]
        first = next((i for i, o in enumerate(ok) if o), None)
        above = ks[first] if first is not None else math.nan
        below = ks[first - 1] if first else math.nan
        fails = [ks[i] for i in range(first + 1, len(ks)) if not ok[i]] if first is not None else []
        rows.append((g, below, above, fails))
    return rows


def climb_title(comments):
    """'5 cars, a = 1: up grades of 0 to 6 %, 60 s each' from the continuation's command line."""
    runs = [c.replace("from: ", "", 1) for c in comments if c.replace("from: ", "", 1).startswith("snakesweep continuation")]
    if not runs:
        return "climbing by k and grade"
    f = command_flags(runs[0])
    grades = f"grades 0 to {100 * abs(float(f.get('to', 'nan'))):g} %, up and down" if "to" in f else "grades"
    return ", ".join(t for t in (train_text(f), grades) if t) + (f"; {f['settle']} s at each grade" if "settle" in f else "")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table")
    p.add_argument("down", nargs="?", help="the same continuation with the grades negated")
    p.add_argument("--v-min", type=float, default=0.1)
    p.add_argument("--share", type=float, default=0.5)
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--figure", help="also draw the climbs (PNG, SVG or PDF)")
    add_figure_options(p)
    a = p.parse_args()
    comments, header, body = read_table(a.table)
    table = climbs(header, body, a.v_min, a.share)
    direction = {k: "+x" for k in table}
    if a.down:
        down_comments, down_header, down_body = read_table(a.down)
        comments += down_comments
        down = climbs(down_header, down_body, a.v_min, a.share, -1.0)
        v0 = first_velocity(header, body)
        for k in table:
            if v0.get(k, 0.0) < 0 and k in down:  # runs towards -x at the first value
                table[k], direction[k] = down[k], "-x"
    if not table:
        print(f"{WHO}: error: {a.table}: no rows of the way out", file=sys.stderr)
        sys.exit(2)
    per_k = summary(table)
    grades = sorted({g for pts in table.values() for g, _ in pts})
    lines = [f"# scripts/kc_climb.py {a.table}{' ' + a.down if a.down else ''} --v-min {a.v_min} --share {a.share}"]
    lines += ["# from: " + c for c in comments]
    lines.append(f"# climbing: velocity up the slope > {a.v_min} m/s and >= {a.share} of the planar speed")
    lines.append("k\tclimbs_to\tturned_at\tuphill")
    lines += [f"{k:g}\t{per_k[k][0]:g}\t{per_k[k][1]:g}\t{direction[k]}" for k in sorted(per_k)]
    lines.append("")
    lines.append("grade\tkc_below\tkc_above\tfail_above")
    kc = kc_of_grade(per_k, grades)
    lines += [f"{g:g}\t{lo:g}\t{hi:g}\t{','.join(f'{k:g}' for k in fails) or '-'}" for g, lo, hi, fails in kc]
    with open(a.output, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"{WHO}: {a.output}: {len(per_k)} ks, {len(grades)} grades")
    if a.figure:
        import matplotlib

        matplotlib.use("Agg")
        import numpy as np
        import textwrap

        from plot_common import legend_beside, save_figure, subplots, title_width

        fig, ax = subplots(a, (8, 4), paper_aspect=1.1)
        ks = sorted(per_k)
        for k in ks:
            pts = table[k]
            ax.scatter([100 * g for g, ok in pts if ok], [k] * sum(ok for _, ok in pts), marker="^", color="tab:green",
                       s=18, label="climbs" if k == ks[0] else None)
            ax.scatter([100 * g for g, ok in pts if not ok], [k] * sum(not ok for _, ok in pts), marker="v",
                       color="tab:red", s=18, label="turned round / rolls down" if k == ks[0] else None)
        g = np.array([r[0] for r in kc])
        hi = np.array([r[2] for r in kc])
        ok = np.isfinite(hi)
        if ok.any():
            ax.step(100 * g[ok], hi[ok], where="post", color="k", lw=1.2, label="$k_c$(grade): smallest k that climbs")
        ax.set_xlabel("grade (%)")
        ax.set_ylabel("$k$ [N]")
        legend_beside(ax, a, fontsize=8, ncol=1)
        ax.set_title(textwrap.fill(climb_title(comments), title_width(a)), fontsize="medium")
        save_figure(fig, a, WHO, path=a.figure)


if __name__ == "__main__":
    main()
