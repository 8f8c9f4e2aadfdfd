"""snakesweep against the replica of the original, side by side: docs/validation/fidelity.md's table.

Runs every case of cases.py in one snakesweep sweep (all cores), measures both programs
with the same statistics (cases.stats), and writes

  tests/data/fidelity_snakesweep.tsv            snakesweep's numbers (same columns as the replica's)
  tests/data/fidelity_snakesweep_ensemble.tsv   the members of the multistable rows (cases.ENSEMBLE)
  docs/validation/fidelity_table.md                        the side-by-side tables (included in docs/validation/fidelity.md)

The replica's numbers come from tests/data/fidelity_oracle.tsv and
tests/data/fidelity_oracle_ensemble.tsv (oracle_runs.sh [--ensemble]; the replica is a
measuring instrument and is not run here).

  /usr/bin/python3 scripts/fidelity/fidelity_table.py [--snakesweep build/sweeps/snakesweep]
      [--threads N] [--preset NAME] [--set key=value ...] [--out-tsv F] [--out-md F] [--keep F.h5 [--reuse]]
"""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cases  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def runs_of(with_ensemble):
    """(case, member) of every run of the sweep, in run order: every case (member 0: seed 0,
    the exact start), then members 1 .. MEMBERS-1 of the ensemble cases (seed = member)."""
    runs = [(n, 0) for n in cases.CASES]
    if with_ensemble:
        runs += [(n, m) for n in cases.ENSEMBLE if n in cases.CASES for m in range(1, cases.MEMBERS)]
    return runs


def config_text(extra, runs, preset=""):
    col = lambda i: ", ".join(f"{cases.CASES[n][i]:g}" for n, _ in runs)
    seeds = ", ".join(str(m) for _, m in runs)
    fixed = "\n".join(f"{k} = {v}" for k, v in extra)
    # the original's runs: every run to its full length (no early stop), every dataset kept
    return (f'name = "fidelity: snakesweep against the replica of the original"\n'
            + (f'preset = "{preset}"\n' if preset else "") + 'record = "all"\n' +
            f"[fixed]\nduration = {cases.T:g}\ntransient = {cases.T0:g}\nrecord_rate = 100\nearly_stop = false\n{fixed}\n"
            f"[[zip]]\nk = [{col(0)}]\na = [{col(1)}]\ncars = [{col(2)}]\nslope = [{col(3)}]\nseed = [{seeds}]\n")


def measure(h5path, runs):
    rows = {}
    with h5py.File(h5path, "r") as f:
        for i, name in enumerate(runs):
            r = f[f"runs/{i:06d}"]
            t = r["t"][:]
            omega = r["omega"][:].astype(float)
            head = r["head_pose"][:, :2]
            yaw = r["joint_yaw"][:].astype(float)
            if yaw.ndim == 1:
                yaw = yaw.reshape(len(t), -1)
            st = cases.stats(t, omega, head, np.array([1.0, 0.0]), yaw)
            rows[name] = st
    return rows


def fmt_pct(a, b):
    if b == 0:
        return "-" if a == 0 else "inf"
    return f"{100 * (a - b) / b:+.1f} %"


def kc_of(table):
    """Smallest k of the a = 1, 5-car k scan that moves (mean |omega| >= 1), with the largest
    k below it that does not: the critical value to the scan's resolution."""
    ks = sorted((float(v["k"]), float(v["mean_abs_omega"])) for n, v in table.items() if n.startswith("k"))
    lo, hi = None, None
    for k, w in ks:
        if w >= 1.0:
            hi = k
            break
        lo = k
    return lo, hi


def read_members(path):
    """case -> [(mean |omega|, mode), ...] in member order."""
    out = {}
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        for line in f:
            r = dict(zip(head, line.rstrip("\n").split("\t")))
            out.setdefault(r["case"], []).append((int(r["member"]), float(r["mean_abs_omega"]), r["mode"]))
    return {c: [(w, mode) for _, w, mode in sorted(v)] for c, v in out.items()}


def covered(ws, others, tol=0.05):
    """How many of the speeds ws lie within tol of one of the speeds others."""
    return sum(any(abs(w - o) <= tol * o for o in others) for w in ws)


def ensemble_table(oracle, ours):
    """The multistable rows member by member. A row agrees when the two ensemble means differ
    by at most 5 % or by twice their combined standard error, whichever is larger (which state
    each member settles in is a draw; five members measure the mix only to that error). The
    states column says whether every member of each program lies within 5 % of a member of
    the other (the same states reached; informative, not the verdict)."""
    lines = ["", f"Multistable rows, member by member ({cases.MEMBERS} members each: snakesweep's seeds "
                 f"0 .. {cases.MEMBERS - 1}, the replica with yaw kicks at 1 s of "
                 + ", ".join(f"{k:g}" for k in cases.KICKS) + " rad/s; mean |omega| over "
                 f"{cases.T0:g}-{cases.T:g} s, rad/s):", "",
             "| case | replica members | snakesweep members | ensemble mean: replica | snakesweep | diff | allowed | "
             "states | verdict |",
             "|---|---|---|---|---|---|---|---|---|"]
    misses = []
    for c in cases.ENSEMBLE:
        if c not in oracle or c not in ours:
            continue
        wo = np.array([w for w, _ in oracle[c]])
        wm = np.array([w for w, _ in ours[c]])
        same = covered(wo, wm) == len(wo) and covered(wm, wo) == len(wm)
        mo, mm = float(wo.mean()), float(wm.mean())
        se = np.sqrt(wo.var(ddof=1) / len(wo) + wm.var(ddof=1) / len(wm))
        allowed = max(0.05 * mo, 2 * float(se))
        ok = abs(mm - mo) <= allowed
        if not ok:
            misses.append(c)
        lines.append(f"| {c} | " + ", ".join(f"{w:.1f}" for w in wo) + " | " + ", ".join(f"{w:.1f}" for w in wm) +
                     f" | {mo:.2f} | {mm:.2f} | {fmt_pct(mm, mo)} | +-{100 * allowed / mo:.1f} % | "
                     f"{'the same' if same else 'differ'} | {'agree' if ok else '**miss**'} |")
    lines += ["", f"Multistable rows that miss (ensemble means apart by more than allowed): {len(misses)} of "
                  f"{len(cases.ENSEMBLE)}" + (": " + ", ".join(misses) if misses else "") + "."]
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--snakesweep", default=os.path.join(ROOT, "build/sweeps/snakesweep"))
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--set", action="append", default=[], help="extra [fixed] key=value for snakesweep")
    ap.add_argument("--preset", default="", help="snakesweep's preset (docs/config.md), e.g. reference")
    ap.add_argument("--out-tsv", default=os.path.join(ROOT, "tests/data/fidelity_snakesweep.tsv"))
    ap.add_argument("--out-ensemble", default=os.path.join(ROOT, "tests/data/fidelity_snakesweep_ensemble.tsv"))
    ap.add_argument("--out-md", default=os.path.join(ROOT, "docs/validation/fidelity_table.md"))
    ap.add_argument("--no-ensemble", action="store_true", help="leave out the ensemble members (for experiments)")
    ap.add_argument("--keep", default="", help="keep snakesweep's HDF5 file here")
    ap.add_argument("--reuse", action="store_true", help="measure the --keep file of an earlier run instead of running")
    ap.add_argument("--cases", default="", help="comma-separated subset (for experiments; the table wants all)")
    a = ap.parse_args()
    if a.cases:
        keep = a.cases.split(",")
        for n in list(cases.CASES):
            if n not in keep:
                del cases.CASES[n]
    extra = [tuple(s.split("=", 1)) for s in a.set]
    if any(k == "seed" for k, _ in extra):
        sys.exit("--set seed=... is taken by the ensemble members")
    runs = runs_of(not a.no_ensemble)
    oracle = cases.read_table(os.path.join(ROOT, "tests/data/fidelity_oracle.tsv"))
    with tempfile.TemporaryDirectory() as d:
        cfg = os.path.join(d, "fidelity.toml")
        out = a.keep or os.path.join(d, "fidelity.h5")
        with open(cfg, "w") as f:
            f.write(config_text(extra, runs, a.preset))
        cmd = [a.snakesweep, "run", cfg, "-o", out, "--force", "-q"]
        if a.threads:
            cmd += ["--threads", str(a.threads)]
        if not (a.reuse and a.keep):
            subprocess.run(cmd, check=True)
        measured = measure(out, runs)
    mine = {n: st for (n, m), st in measured.items() if m == 0}
    command = ("/usr/bin/python3 scripts/fidelity/fidelity_table.py" + (f" --preset {a.preset}" if a.preset else "")
               + "".join(f" --set {k}={v}" for k, v in extra))
    with open(a.out_tsv, "w") as f:
        f.write("\t".join(cases.COLUMNS) + "\n")
        for name, st in mine.items():
            f.write(cases.row(name, st, command) + "\n")
    ours = cases.read_table(a.out_tsv)
    ensemble_lines = []
    if not a.no_ensemble:
        with open(a.out_ensemble, "w") as f:
            f.write("\t".join(cases.ENSEMBLE_COLUMNS) + "\n")
            for (n, m), st in measured.items():
                if n in cases.ENSEMBLE:
                    f.write(cases.ensemble_row(n, m, st, command + f" (seed {m})") + "\n")
        ensemble_lines = ensemble_table(read_members(os.path.join(ROOT, "tests/data/fidelity_oracle_ensemble.tsv")),
                                        read_members(a.out_ensemble))

    lines = ["| case | k | a | cars | grade | mean abs omega: replica | snakesweep | diff | v_up (m/s): replica | snakesweep "
             "| mode: replica | snakesweep | yaw freq (Hz): replica | snakesweep | last yaw amp (rad): replica | snakesweep |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    misses = []
    for name in cases.CASES:
        o, m = oracle[name], ours[name]
        wo, wm = float(o["mean_abs_omega"]), float(m["mean_abs_omega"])
        last = lambda r: r["yaw_amp"].split(",")[-1] if r["yaw_amp"] else "-"
        diff = fmt_pct(wm, wo)
        ok_w = (wo == 0 and wm < 1) or (wo > 0 and abs(wm - wo) <= 0.05 * wo)
        ok_mode = o["mode"] == m["mode"]
        multistable = name in cases.ENSEMBLE and not a.no_ensemble
        if not (ok_w and ok_mode) and not multistable:
            misses.append(name)
        mark = "" if ok_w and ok_mode else (" (multistable: its ensemble below)" if multistable else " **miss**")
        lines.append(f"| {name}{mark} | {o['k']} | {o['a']} | {o['cars']} | {o['grade']} | {wo:.2f} | {wm:.2f} | {diff} | "
                     f"{float(o['v_up']):+.3f} | {float(m['v_up']):+.3f} | {o['mode']} | {m['mode']} | "
                     f"{float(o['yaw_freq']):.2f} | {float(m['yaw_freq']):.2f} | {last(o)} | {last(m)} |")
    klo, khi = kc_of({n: oracle[n] for n in cases.CASES})
    mlo, mhi = kc_of(ours)
    lines += ["", f"k_c (a = 1, 5 cars, from rest; smallest k of the scan that moves): replica in ({klo}, {khi}], "
                  f"snakesweep in ({mlo}, {mhi}].",
              "", "First 60 s at k = 1 (mean |omega| in 4 s bins, rad/s):", "",
              "| t (s) | " + " | ".join(f"{4 * i}-{4 * i + 4}" for i in range(15)) + " |",
              "|---|" + "---|" * 15,
              "| replica | " + " | ".join(oracle["k1"]["course"].split(",")) + " |",
              "| snakesweep | " + (" | ".join(ours["k1"]["course"].split(",")) if "k1" in ours else "-") + " |",
              "", f"Snaking onset at k = 1 (first 1 s bin with a last-joint yaw swing > 0.05 rad): replica "
                  f"{oracle['k1']['onset']} s, snakesweep {ours.get('k1', {}).get('onset', '-')} s. Yaw amplitude per joint "
                  f"at k = 1, head to tail: replica {oracle['k1']['yaw_amp']}, snakesweep "
                  f"{ours.get('k1', {}).get('yaw_amp', '-')} rad.",
              "", f"Rows that miss (mean |omega| off by more than 5 % or another mode; the multistable rows are "
                  f"judged by their ensembles below): {len(misses)} of {len(cases.CASES)}"
                  + (": " + ", ".join(misses) if misses else "") + ".",
              "", f"snakesweep: `{command}`; replica: tests/data/fidelity_oracle.tsv."] + ensemble_lines
    with open(a.out_md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
