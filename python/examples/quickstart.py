#!/usr/bin/python3
"""The walk-through of docs/python.md ("Run from Python") as one script, run by the test suite:
one run and its omega(t); a quench of k with save/restore; a numpy series classified; a small
sweep read back with xarray. Writes its pictures and the sweep into --out.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/quickstart.py --out quickstart/
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

import snakesweep  # noqa: E402

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
p.add_argument("--out", default="quickstart")
out = p.parse_args().out
os.makedirs(out, exist_ok=True)

# 1. One run: every recorded array with the file's names, shapes and units.
r = snakesweep.simulate(cars=5, k=2, a=1, duration=60)
print(r)                                               # <Record ok, t = 0..60 s, ..., hash ...>
fig, ax = plt.subplots(figsize=(7, 3))
ax.plot(r.t, r.omega[:, 0], lw=0.7, label=r.columns["omega"][0])
ax.set(xlabel="t [s]", ylabel=f"omega [{r.units['omega']}]", title=f"5 cars, k = 2 N: {r.summary['mean_omega']:.1f} rad/s")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "omega.png"))

# 2. A quench: run to a steady state, save it, drop k below k_c, and go back to the state.
sim = snakesweep.Simulation(cars=5, k=2)
sim.advance(40)
state = sim.save_state()
sim.set_drive(k=0.1)                                   # the rod constant [N], a kept
sim.advance(20)
quenched = np.abs(sim.observe()["omega"]).mean()
sim.restore_state(state)                               # exactly the state at t = 40 s
sim.set_drive(k=2)
sim.advance(20)
print(f"mean |omega| 20 s after the quench {quenched:.2f} rad/s, without it {np.abs(sim.observe()['omega']).mean():.2f}")
assert sim.time == 60

# 3. Is this series chaotic? The same answer as `snakesweep series FILE --json`.
x = np.empty(20000)
x[0] = 0.4
for i in range(1, len(x)):
    x[i] = 3.9 * x[i - 1] * (1 - x[i - 1])             # the logistic map
result = snakesweep.series(x, dt=1.0)
print(result["label"], result["lyapunov"])             # chaotic, about 0.49 per step
assert result["label"] == "chaotic"

# 4. A small sweep into one file, read back as a table and a grid.
path = os.path.join(out, "small.h5")
snakesweep.run({"name": "quickstart", "fixed": {"cars": 2, "duration": 10, "transient": 5},
                "vary": {"k": [0.2, 1, 2], "a": [1, 1.5]}}, path, force=True,
               progress=lambda done, total, failed: print(f"  run {done} of {total}"))
with h5py.File(path, "r") as f:
    df = pd.DataFrame(f["summary"][:])
df["label"] = df["label"].str.decode("utf-8")
print(df.pivot_table(index="a", columns="k", values="label", aggfunc="first"))
grid = df.set_index(["k", "a"])["mean_abs_omega"].to_xarray()
print(grid.sel(a=1.0).values)
assert grid.shape == (3, 2)
print(f"quickstart: wrote {out}/omega.png and {path}")
