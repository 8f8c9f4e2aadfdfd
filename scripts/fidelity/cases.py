"""The cases of the fidelity table and the statistics both programs are judged by.

One definition of every case (k, a, cars, grade) and of every statistic, used for the
replica of the original (oracle_runs.sh) and for snakesweep (fidelity_table.py), so the two
columns of docs/validation/fidelity.md are measured the same way:

  mean_abs_omega  mean |omega| of all wheels over t in [T0, T]            rad/s
  v_up            head displacement along uphill (the start heading) / window   m/s
  yaw_amp         per joint, sqrt(2) x RMS of the yaw about its mean over the window  rad
  yaw_freq        dominant frequency of the last joint's yaw (window)      Hz
  mode            stationary (mean |omega| < 1 rad/s), straight (every yaw_amp < 0.02 rad),
                  snaking (a line holds >= 50 % of the last yaw's power), else irregular
  onset           first time the last joint's yaw swings over 0.05 rad in a 1 s bin   s
  course          mean |omega| in 4 s bins over the first 60 s              rad/s

Usage (called by the scripts): cases.py oracle-commands | oracle-ensemble-commands | header |
  ensemble-header | oracle-stats NAME[:MEMBER] STDOUT CSV CMD
"""
import sys

import numpy as np

T, T0 = 300.0, 240.0

# name -> (k, a, cars, grade)
CASES = {}
for _k in [0.3, 0.33, 0.34, 0.35, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0]:
    CASES[f"k{_k:g}"] = (_k, 1.0, 5, 0.0)
for _a in [0.75, 1.5]:
    for _k in [1.0, 2.0]:
        CASES[f"a{_a:g}_k{_k:g}"] = (_k, _a, 5, 0.0)
for _n in [2, 3]:
    CASES[f"cars{_n}_k1"] = (1.0, 1.0, _n, 0.0)
for _g in [0.05, -0.05]:
    CASES[f"grade{_g:+g}_k1.2"] = (1.2, 1.0, 5, _g)

# Rows where the train settles in one of several coexisting states (found by replicas of
# snakesweep's runs: the state depends on a 1e-3 rad change of the start). For these the table
# also compares ensembles: snakesweep's replicas (seed 0 .. MEMBERS-1: every wheel's start
# angle shifted by ~1e-3 rad) against the replica of the original given the same number of
# small yaw kicks early in the acceleration (kickT = 1 s, kickW in KICKS rad/s added to the
# middle car's yaw rate; none for member 0).
ENSEMBLE = ["k1.5", "k3", "k5", "a0.75_k2", "a1.5_k2"]
KICKS = [0.0, 0.01, -0.01, 0.03, -0.03]
MEMBERS = len(KICKS)
ENSEMBLE_COLUMNS = ["case", "member", "mean_abs_omega", "mode", "yaw_freq", "command"]

COLUMNS = ["case", "k", "a", "cars", "grade", "mean_abs_omega", "v_up", "yaw_amp", "yaw_freq", "mode", "onset",
           "course", "command"]


def oracle_args(case):
    k, a, cars, grade = CASES[case]
    return [f"k={k:g}", f"a={a:g}", f"cars={cars}", f"slope={grade:g}", f"T={T:g}", f"t0={T0:g}"]


def stats(t, omega, head_xy, uphill, yaw):
    """t (n,), omega (n, wheels), head_xy (n, 2), uphill unit 2-vector, yaw (n, joints)."""
    w = t >= T0 - 1e-9
    tw = t[w]
    out = {"mean_abs_omega": float(np.mean(np.abs(omega[w])))}
    d = head_xy[w][-1] - head_xy[w][0]
    out["v_up"] = float(np.dot(d, uphill) / (tw[-1] - tw[0]))
    if yaw.shape[1] == 0:
        amp = np.zeros(0)
    else:
        yw = yaw[w] - yaw[w].mean(axis=0)
        amp = np.sqrt(2.0) * np.sqrt(np.mean(yw ** 2, axis=0))
    out["yaw_amp"] = ",".join(f"{x:.3f}" for x in amp)
    freq, line = 0.0, 0.0
    if yaw.shape[1] > 0:
        y = yaw[w][:, -1] - yaw[w][:, -1].mean()
        dt = float(np.median(np.diff(tw)))
        p = np.abs(np.fft.rfft(y * np.hanning(len(y)))) ** 2
        f = np.fft.rfftfreq(len(y), dt)
        p[0] = 0
        i = int(np.argmax(p))
        freq = float(f[i])
        df = f[1] - f[0]
        near = np.abs(f - f[i]) <= max(0.1, 2 * df)
        line = float(p[near].sum() / max(p.sum(), 1e-300))
    out["yaw_freq"] = freq
    if out["mean_abs_omega"] < 1.0:
        mode = "stationary"
    elif amp.size == 0 or float(amp.max()) < 0.02:
        mode = "straight"
    elif line >= 0.5:
        mode = "snaking"
    else:
        mode = "irregular"
    out["mode"] = mode
    onset = float("nan")
    if yaw.shape[1] > 0:
        last = yaw[:, -1]
        for s in range(int(t[-1])):
            b = (t >= s) & (t < s + 1)
            if b.any() and 0.5 * (last[b].max() - last[b].min()) > 0.05:
                onset = float(s)
                break
    out["onset"] = onset
    course = []
    for s in range(0, 60, 4):
        b = (t >= s) & (t < s + 4)
        course.append(float(np.mean(np.abs(omega[b]))) if b.any() else float("nan"))
    out["course"] = ",".join(f"{x:.2f}" for x in course)
    return out


def oracle_stats(case, csv_path):
    """The statistics of a replica run from its 100 Hz CSV (t, the wheels' omegas, the head's
    x y vx vy, the joints' yaws; uphill is +y)."""
    cars = CASES[case][2]
    d = np.loadtxt(csv_path, delimiter=",", ndmin=2)
    nw = 2 * cars
    return stats(d[:, 0], d[:, 1:1 + nw], d[:, 1 + nw:3 + nw], np.array([0.0, 1.0]), d[:, 5 + nw:5 + nw + cars - 1])


def oracle_member_args(case, member):
    kick = KICKS[member]
    return oracle_args(case) + (["kickT=1", f"kickW={kick:g}"] if kick != 0 else [])


def ensemble_row(case, member, st, command):
    return "\t".join([case, str(member), f"{st['mean_abs_omega']:.3f}", st["mode"], f"{st['yaw_freq']:.3f}", command])


def row(case, st, command):
    k, a, cars, grade = CASES[case]
    vals = [case, f"{k:g}", f"{a:g}", str(cars), f"{grade:g}", f"{st['mean_abs_omega']:.3f}", f"{st['v_up']:.4f}",
            st["yaw_amp"], f"{st['yaw_freq']:.3f}", st["mode"], f"{st['onset']:g}", st["course"], command]
    return "\t".join(vals)


def read_table(path):
    rows = {}
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        for line in f:
            vals = line.rstrip("\n").split("\t")
            rows[vals[0]] = dict(zip(head, vals))
    return rows


def main(argv):
    cmd = argv[1]
    if cmd == "oracle-commands":
        for c in CASES:
            print(c, *oracle_args(c))
    elif cmd == "oracle-ensemble-commands":
        for c in ENSEMBLE:
            for m in range(MEMBERS):
                print(f"{c}:{m}", *oracle_member_args(c, m))
    elif cmd == "header":
        print("\t".join(COLUMNS))
    elif cmd == "ensemble-header":
        print("\t".join(ENSEMBLE_COLUMNS))
    elif cmd == "oracle-stats":
        case, stdout_path, csv_path, command = argv[2:6]
        st = oracle_stats(case.split(":")[0], csv_path)
        result = [l for l in open(stdout_path) if l.startswith("RESULT")]
        if not result:
            sys.exit(f"{case}: no RESULT line in {stdout_path}")
        if ":" in case:  # an ensemble member, case:member
            name, member = case.split(":")
            print(ensemble_row(name, int(member), st, "lpz_replica " + command))
        else:
            print(row(case, st, "lpz_replica " + command))
    else:
        sys.exit(f"unknown command {cmd}")


if __name__ == "__main__":
    main(sys.argv)
