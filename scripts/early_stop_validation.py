#!/usr/bin/python3
"""The early stop (sweeps/run/early_stop.hpp) against the same runs at full length.

For each example config, runs it as given (early_stop on, the sweep default) and again with
`early_stop = false` added to its [fixed] table (the adaptive example: the full grid of
phase_ka_full.toml at full length, so that a filled cell is also compared), both under
/usr/bin/time, and compares run by run (matched by their parameter values): the label, and
every summary statistic, relative to max(|full-length value|, floor) with the floors of the
rule (0.5 rad/s for wheel rates, 1 cm/s for velocities, 1 m for the displacement).
Prints a Markdown report (docs/validation/early_stop.md is made by it).

    /usr/bin/python3 scripts/early_stop_validation.py [--binary build/sweeps/snakesweep]
        [--work /tmp/early_stop] [--threads 2] [--only NAME]
"""
import argparse
import os
import re
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = [
    # name, config run with the early stop, reference config run at full length
    ("phase diagram", "sweeps/examples/phase_diagram.toml", "sweeps/examples/phase_diagram.toml"),
    ("adaptive", "sweeps/examples/phase_ka_adaptive.toml", "sweeps/examples/phase_ka_full.toml"),
    ("paper modes", "sweeps/examples/paper_modes.toml", "sweeps/examples/paper_modes.toml"),
]
# statistic: floor of its scale; the first three do not depend on where the train points
INVARIANT = {"mean_omega": 0.5, "mean_abs_omega": 0.5, "mean_speed": 0.01}
DIRECTIONAL = {"mean_v_forward": 0.01, "v_slope": 0.01, "displacement": 1.0}
KEYS = ("cars", "k", "a", "reverse", "slope", "seed")


def full_length(config, path):
    """The config with early_stop = false in its [fixed] table (added if it has none)."""
    text = open(config).read()
    if re.search(r"^\[fixed\]\s*$", text, re.M):
        text = re.sub(r"^\[fixed\]\s*$", "[fixed]\nearly_stop = false", text, count=1, flags=re.M)
    else:
        text = "[fixed]\nearly_stop = false\n" + text
    with open(path, "w") as f:
        f.write(text)
    return path


def run(binary, config, out, threads):
    """Runs a sweep; returns the CPU seconds (user + sys) of the whole command."""
    cmd = ["/usr/bin/time", "-f", "%U %S", binary, "run", config, "-o", out, "--threads", str(threads), "--force", "-q"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + p.stderr)
    user, sys_ = p.stderr.strip().splitlines()[-1].split()
    return float(user) + float(sys_)


def rows(path):
    with h5py.File(path, "r") as f:
        s = f["summary"][:]
    out = {}
    for r in s:
        key = tuple(round(float(r[k]), 9) for k in KEYS if k in s.dtype.names)
        out[key] = {n: (r[n].decode() if isinstance(r[n], bytes) else r[n]) for n in s.dtype.names}
    return out


def compare(name, es_path, full_path, cpu_es, cpu_full):
    es, full = rows(es_path), rows(full_path)
    lines = [f"### {name}", ""]
    matched = [k for k in es if k in full]
    settled = [k for k in matched if str(es[k]["stop_reason"]).startswith("settled")]
    sim_es = sum(float(es[k]["stopped_at"]) for k in es)
    sim_full_same = sum(float(full[k]["stopped_at"]) for k in matched)
    sim_full = sum(float(r["stopped_at"]) for r in full.values())
    label_diff = [k for k in matched if es[k]["label"] != full[k]["label"]]
    lines.append(f"runs {len(es)} (matched {len(matched)} of the reference's {len(full)}), settled early {len(settled)}; "
                 f"simulated {sim_es:.0f} s against {sim_full_same:.0f} s for the same runs at full length "
                 f"({sim_full:.0f} s for the reference); CPU {cpu_es:.1f} s against {cpu_full:.1f} s "
                 f"(x{cpu_full / cpu_es:.2f})")
    lines.append("")
    lines.append(f"labels equal to the full-length run's: {len(matched) - len(label_diff)} of {len(matched)}")
    for k in label_diff:
        lines.append(f"- {dict(zip(KEYS, k))}: {es[k]['label']} (stopped {es[k]['stop_reason']} at "
                     f"{float(es[k]['stopped_at']):.0f} s) against {full[k]['label']} at full length")
    reasons = {}
    for k in es:
        reasons[es[k]["stop_reason"]] = reasons.get(es[k]["stop_reason"], 0) + 1
    lines.append("")
    lines.append("stops: " + ", ".join(f"{r} {n}" for r, n in sorted(reasons.items())))
    lines.append("")
    lines.append("| statistic | floor | runs stopped early within 1 % | largest difference | where |")
    lines.append("|---|---|---|---|---|")
    for stat, floor in list(INVARIANT.items()) + list(DIRECTIONAL.items()):
        d = []
        for k in settled:
            a, b = float(es[k][stat]), float(full[k][stat])
            d.append((abs(a - b) / max(abs(b), floor), k))
        if not d:
            continue
        worst = max(d)
        within = sum(1 for x, _ in d if x <= 0.01)
        where = dict(zip(KEYS, worst[1]))
        lines.append(f"| {stat} | {floor:g} | {within} of {len(d)} | {100 * worst[0]:.2f} % | "
                     f"k = {where.get('k', 0):.3g}, a = {where.get('a', 0):.3g} ({es[worst[1]]['label']}) |")
    lines.append("")
    return lines, len(label_diff)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "sweeps", "snakesweep"))
    ap.add_argument("--work", default="/tmp/early_stop")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--only", help="one example by name")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    out = ["## Early stop against full length (`scripts/early_stop_validation.py`)", ""]
    bad = 0
    for name, config, reference in EXAMPLES:
        if a.only and a.only != name:
            continue
        tag = name.replace(" ", "_")
        es_h5, full_h5 = os.path.join(a.work, tag + "_es.h5"), os.path.join(a.work, tag + "_full.h5")
        cpu_es = run(a.binary, os.path.join(ROOT, config), es_h5, a.threads)
        ref = full_length(os.path.join(ROOT, reference), os.path.join(a.work, tag + "_full.toml"))
        cpu_full = run(a.binary, ref, full_h5, a.threads)
        lines, n = compare(f"{name} (`{config}`)", es_h5, full_h5, cpu_es, cpu_full)
        bad += n
        out += lines
        print("\n".join(lines), file=sys.stderr)
    print("\n".join(out))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
