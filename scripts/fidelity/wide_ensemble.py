#!/usr/bin/env python3
"""Wide ensembles of the multistable rows: which share of starts ends in which state.

The fidelity table judges a multistable row by five members per program
(docs/validation/fidelity.md: "five draws do not tell the mixes apart"). This runs many more, for the
rows and settings given, and compares the share of members in the upper state between the
replica of the original and snakesweep; the upper state: mean |omega| above a border per case
(UPPER), or for another case above the middle of the widest gap between the members' values.

Members: snakesweep's seeds 0 .. N-1 (every wheel's start angle shifted by ~1e-3 rad; seed 0
the exact start), the replica's yaw kicks at 1 s of 0, +-0.005, +-0.010, ... rad/s (member 0
none), as the fidelity table's five (cases.py) but finer and more. Where a kick and its
opposite give mirror images (the same mean |omega| within MIRROR), they count as one draw.

  # the replica's members (the measuring instrument; ~70 s a run), kept as data:
  /usr/bin/python3 scripts/fidelity/wide_ensemble.py oracle --oracle BIN --members 20 \
      --out tests/data/fidelity_oracle_wide_ensemble.tsv
  # snakesweep's, at each setting (NAME=key:value,...; preset:NAME for a preset):
  /usr/bin/python3 scripts/fidelity/wide_ensemble.py snakesweep --snakesweep BIN --members 20 \
      --setting defaults= --setting 2ms10=dt:0.002,solver_iterations:10 \
      --setting 3ms12=dt:0.003,solver_iterations:12 --out tests/data/fidelity_snakesweep_wide_ensemble.tsv
  # the comparison:
  /usr/bin/python3 scripts/fidelity/wide_ensemble.py compare \
      --oracle-tsv tests/data/fidelity_oracle_wide_ensemble.tsv \
      --snakesweep-tsv tests/data/fidelity_snakesweep_wide_ensemble.tsv --out-md docs/validation/fidelity_wide_ensemble.md
"""
import argparse
import glob
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cases  # noqa: E402
import fidelity_table  # noqa: E402

DEFAULT_CASES = "k1.5,a1.5_k2,k3,a0.75_k2"
GAP = 5.0  # rad/s: two states are told apart only by a gap this wide between members
# The border between the lower and the upper states where both programs' members show them
# (rad/s; docs/validation/fidelity.md): k = 1.5 settles at 27.6-28 or at 35-39 (a few members still
# between, 28.5-32.5, counted lower), a = 1.5 k = 2 at 25-33 or 43-51, k = 3 at 38-43 or 48-52.
# a = 0.75 k = 2 has none: its members spread over 28.3-33 with a few at 35-37.5 (the means tell).
UPPER = {"k1.5": 33.0, "a1.5_k2": 38.0, "k3": 45.0}


def kick(member):
    """The replica's yaw kick of a member, rad/s: 0, +0.005, -0.005, +0.010, -0.010, ..."""
    if member == 0:
        return 0.0
    return 0.005 * ((member + 1) // 2) * (1 if member % 2 else -1)


def run_oracle(args):
    """One replica member, measured from its CSV as the fidelity table measures it (cases.py)."""
    binary, case, member = args
    extra = [] if member == 0 else ["kickT=1", f"kickW={kick(member):g}"]
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([binary] + cases.oracle_args(case) + extra + ["csv=1", "print=100000"], cwd=d, check=True,
                       capture_output=True)
        csvs = glob.glob(os.path.join(d, "omega_*.csv"))
        if len(csvs) != 1:
            raise SystemExit(f"the replica wrote {len(csvs)} CSV files for {case} member {member}")
        return case, member, cases.oracle_stats(case, csvs[0])["mean_abs_omega"]


MIRROR = 1e-3  # relative: a member this close to its opposite-kick partner is its mirror image


def read_tsv(path, program="replica"):
    """{program: {case: {member: mean |omega|}}} of a members file (the replica's has no
    program column: all its rows are `program`). A replica member with a negative kick is left
    out where it is within MIRROR of the member with the same positive kick: the train is
    left-right symmetric, so in a regular regime the two runs are mirror images (k = 1.5: the
    pairs agree to 0.04 %), one draw, not two; where the dynamics amplifies the replica's own
    small asymmetries (a = 1.5 k = 2, k = 3: pairs apart by up to 13 rad/s) both are kept."""
    rows, kicks = {}, {}
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        for line in f:
            r = dict(zip(head, line.rstrip("\n").split("\t")))
            prog = r.get("setting", program)
            rows.setdefault(prog, {}).setdefault(r["case"], {})[int(r["member"])] = float(r["mean_abs_omega"])
            if "kickW" in r:
                kicks.setdefault(r["case"], {})[float(r["kickW"])] = int(r["member"])
    for case, by_kick in kicks.items():
        members = rows[program][case]
        for w, m in by_kick.items():
            partner = by_kick.get(-w)
            if w < 0 and partner is not None and abs(members[m] - members[partner]) <= MIRROR * abs(members[partner]):
                del members[m]
    return rows


def run_snakesweep(binary, members, case_names, setting, threads):
    """Mean |omega| (window of the fidelity table) of every member of every case: one sweep
    written and measured as fidelity_table.py does."""
    runs = [(n, m) for n in case_names for m in range(members)]
    extra, preset = [], ""
    for kv in filter(None, setting.split(",")):
        k, v = kv.split(":", 1)
        if k == "preset":
            preset = v
        else:
            extra.append((k, v))
    with tempfile.TemporaryDirectory() as d:
        cfg, h5 = os.path.join(d, "wide.toml"), os.path.join(d, "wide.h5")
        with open(cfg, "w") as f:
            f.write(fidelity_table.config_text(extra, runs, preset))
        cmd = [binary, "run", cfg, "-o", h5, "--force", "-q", "--no-classify"]
        if threads:
            cmd += ["--threads", str(threads)]
        subprocess.run(cmd, check=True)
        measured = fidelity_table.measure(h5, runs)
    out = {}
    for (n, m), st in measured.items():
        out.setdefault(n, {})[m] = st["mean_abs_omega"]
    return out


def split(values):
    """The threshold between two states (the middle of the widest gap, if >= GAP), or None."""
    v = sorted(values)
    gaps = [(v[i + 1] - v[i], 0.5 * (v[i + 1] + v[i])) for i in range(len(v) - 1)]
    best = max(gaps, default=(0, None))
    return best[1] if best[0] >= GAP else None


def share_interval(k, n):
    """Wilson 95 % interval of a share k / n."""
    if n == 0:
        return (0.0, 1.0)
    z, p = 1.96, k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, c - h), min(1.0, c + h))


def fisher_two_sided(a, n1, b, n2):
    """Fisher's exact test of a / n1 against b / n2 (hypergeometric, two-sided)."""
    total, k = n1 + n2, a + b
    def p(x):
        return math.comb(n1, x) * math.comb(n2, k - x) / math.comb(total, k)
    p0 = p(a)
    lo, hi = max(0, k - n2), min(k, n1)
    return min(1.0, sum(p(x) for x in range(lo, hi + 1) if p(x) <= p0 * (1 + 1e-9)))


def t975(df):
    """The 97.5 % quantile of Student's t with df degrees of freedom (Cornish-Fisher series in
    1 / df; within 0.1 % of the table from df = 5 on)."""
    z = 1.959964
    return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df * df)


def mean_difference(a, b):
    """(mean a - mean b) / mean b in %, with Welch's 95 % interval of it (None if too few)."""
    if len(a) < 2 or len(b) < 2:
        return None
    ma, mb = float(np.mean(a)), float(np.mean(b))
    va, vb = float(np.var(a, ddof=1)) / len(a), float(np.var(b, ddof=1)) / len(b)
    se = math.sqrt(va + vb)
    df = (va + vb) ** 2 / ((va * va / (len(a) - 1) if va else 0) + (vb * vb / (len(b) - 1) if vb else 0) or 1e-300)
    h = t975(max(df, 1.0)) * se
    return tuple(100 * x / mb for x in (ma - mb, ma - mb - h, ma - mb + h))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("what", choices=["oracle", "snakesweep", "compare"])
    ap.add_argument("--members", type=int, default=20)
    ap.add_argument("--cases", default=DEFAULT_CASES)
    ap.add_argument("--oracle", help="the replica's binary (oracle)")
    ap.add_argument("--out", help="TSV of the members (oracle, snakesweep)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--snakesweep", help="snakesweep's binary (snakesweep)")
    ap.add_argument("--setting", action="append", default=[],
                    help="NAME=key:value,... ([fixed] keys, or preset:NAME); NAME= alone: the defaults")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--oracle-tsv", help="the replica's members (compare)")
    ap.add_argument("--snakesweep-tsv", help="snakesweep's members (compare)")
    ap.add_argument("--out-md", help="the comparison as markdown (compare)")
    a = ap.parse_args()
    names = a.cases.split(",")
    for n in names:
        if n not in cases.CASES:
            sys.exit(f"unknown case {n!r} (cases.py CASES)")
    if a.what == "oracle":
        if not (a.oracle and a.out):
            sys.exit("oracle needs --oracle BIN and --out FILE.tsv")
        jobs = [(os.path.realpath(a.oracle), n, m) for n in names for m in range(a.members)]
        with ThreadPoolExecutor(a.jobs) as ex:
            rows = list(ex.map(run_oracle, jobs))
        command = (f"/usr/bin/python3 scripts/fidelity/wide_ensemble.py oracle --oracle BIN --members {a.members}"
                   f" --cases {a.cases}")
        with open(a.out, "w") as f:
            f.write("case\tmember\tmean_abs_omega\tkickW\tcommand\n")
            for n, m, w in rows:
                f.write(f"{n}\t{m}\t{w:.3f}\t{kick(m):g}\t{command}\n")
        print(f"wrote {a.out} ({len(rows)} members)")
        return
    if a.what == "snakesweep":
        if not (a.snakesweep and a.setting and a.out):
            sys.exit("snakesweep needs --snakesweep BIN, --out FILE.tsv and at least one --setting")
        with open(a.out, "w") as f:
            f.write("setting\tcase\tmember\tmean_abs_omega\tcommand\n")
            for s in a.setting:
                label, _, setting = s.partition("=")
                command = (f"/usr/bin/python3 scripts/fidelity/wide_ensemble.py snakesweep --members {a.members}"
                           f" --cases {a.cases} --setting {s}")
                for n, members in run_snakesweep(a.snakesweep, a.members, names, setting, a.threads).items():
                    for m, w in sorted(members.items()):
                        f.write(f"{label}\t{n}\t{m}\t{w:.3f}\t{command} (seed {m})\n")
        print(f"wrote {a.out}")
        return
    if not (a.oracle_tsv and a.snakesweep_tsv):
        sys.exit("compare needs --oracle-tsv and --snakesweep-tsv")
    results = read_tsv(a.oracle_tsv)
    results.update(read_tsv(a.snakesweep_tsv))
    oracle = results["replica"]
    members = max(len(v) for p, r in results.items() if p != "replica" for v in r.values())
    lines = [f"Members: {members} per setting and case (snakesweep seeds 0 .. {members - 1}); the replica's yaw kicks "
             f"0, +-0.005, +-0.010, ... rad/s, a negative kick left out where its run is the mirror image of the "
             f"positive one's (mean |omega| within {MIRROR * 100:g} %: one draw, not two). "
             f"Upper state: mean |omega| (t = {cases.T0:g}-{cases.T:g} s) above "
             f"the border of wide_ensemble.py's UPPER (else the middle of the widest gap >= {GAP:g} rad/s among "
             f"all members of the case). Fisher's exact test of the share against the replica's (two-sided).", "",
             "The mean against the replica's: the difference in % with Welch's 95 % interval.", "",
             "| case | program | members (rad/s, sorted) | mean | mean vs replica | upper state | "
             "share (95 % interval) | Fisher p vs replica |", "|---|---|---|---|---|---|---|---|"]
    names = [n for n in names if n in oracle]
    for n in names:
        everything = [w for r in results.values() for w in r.get(n, {}).values()]
        cut = UPPER.get(n, split(everything))
        ro = list(oracle.get(n, {}).values())
        ko = sum(w > cut for w in ro) if cut is not None else 0
        for label, r in results.items():
            vals = sorted(r.get(n, {}).values())
            if not vals:
                continue
            k = sum(w > cut for w in vals) if cut is not None else 0
            lo, hi = share_interval(k, len(vals))
            p = "-" if label == "replica" or cut is None else f"{fisher_two_sided(k, len(vals), ko, len(ro)):.2f}"
            d = None if label == "replica" else mean_difference(vals, ro)
            diff = "-" if d is None else f"{d[0]:+.1f} % ({d[1]:+.1f} to {d[2]:+.1f})"
            lines.append(f"| {n} | {label} | {', '.join(f'{w:.1f}' for w in vals)} | {np.mean(vals):.2f} | {diff} | "
                         f"{'> %.1f' % cut if cut is not None else 'one state'} | {k}/{len(vals)} "
                         f"({lo:.2f}-{hi:.2f}) | {p} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out_md:
        with open(a.out_md, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
