#!/usr/bin/env python3
"""How to read a snakesweep file from Python with pandas and xarray (docs/python.md): through
snakesweep.open, the program's own reader (files of either format).

    /usr/bin/python3 scripts/read_sweep_example.py OUT.h5 [--run ID]

Prints: the /summary table as a pandas DataFrame (its shape and first rows), the runs per
label with their mean wheel speed, the label of every (k, a) point as a pivot table, the
mean |omega| over the swept parameters as an xarray DataArray, and one run's omega(t) as an
xarray DataArray with its time and wheel coordinates (mean and standard deviation per wheel
after the transient). Exit status 2 if the file is not a snakesweep file.
"""
import argparse
import os
import sys

import numpy as np
import pandas as pd
import xarray as xr

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import fail, open_sweep, run_id_of  # noqa: E402

WHO = "read_sweep_example"


def run_omega(sweep, run_id):
    """omega(t) of one run as an xarray DataArray with dimensions (t, wheel)."""
    r = sweep.runs[run_id]
    return xr.DataArray(r.omega, dims=("t", "wheel"), coords={"t": r.t, "wheel": r.columns["omega"]},
                        name="omega", attrs={"units": r.units["omega"], "run": f"{run_id:06d}",
                                             "k": r.attrs["k"], "a": r.attrs["a"]})


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", help="run id for the omega(t) example (default: the first run)")
    a = p.parse_args()
    sweep = open_sweep(a.file, WHO)  # snakesweep.open: the program's reader, either format
    df = sweep.summary.set_index("run_id")
    units = sweep.summary.attrs["units"]
    swept = sweep.swept
    print(f"summary: {df.shape[0]} runs x {df.shape[1]} columns; swept: {', '.join(swept) or 'nothing'}; "
          f"format {sweep.format_version}")
    print(df[swept + ["status", "mean_abs_omega", "mean_speed"]].head().to_string())

    if "label" in df.columns:
        by_label = df.groupby("label")["mean_abs_omega"].agg(["count", "mean"])
        print(f"\nruns per label, mean |omega| [{units.get('mean_abs_omega', '')}]:")
        print(by_label.to_string())
        if len(swept) >= 2:
            print(f"\nlabel of every ({swept[0]}, {swept[1]}) point:")
            print(df.pivot_table(index=swept[1], columns=swept[0], values="label", aggfunc="first").to_string())

    if swept:
        grid = sweep.to_xarray("mean_abs_omega")["mean_abs_omega"]
        print(f"\nmean |omega| as xarray: dims {dict(grid.sizes)}, max {float(grid.max()):.3f} at "
              + ", ".join(f"{d} = {float(grid[d][i]):g}" for d, i in
                          zip(grid.dims, np.unravel_index(int(np.nanargmax(grid.values)), grid.shape))))

    run_id = run_id_of(a.run, WHO) if a.run else sorted(sweep.runs)[0]
    if run_id not in sweep.runs:
        fail(WHO, f"{a.file} has no run {run_id:06d}")
    om = run_omega(sweep, run_id)
    attrs = sweep.runs[run_id].attrs  # the statistics window: stat_from (later than the transient if stopped early)
    steady = om.sel(t=slice(float(attrs.get("stats.stat_from", attrs["transient"])), None))
    print(f"\nrun {run_id:06d} (k = {om.attrs['k']:g}, a = {om.attrs['a']:g}): omega {dict(om.sizes)} [{om.attrs['units']}]")
    stats = pd.DataFrame({"mean": steady.mean("t").values, "std": steady.std("t").values}, index=om.wheel.values)
    print(stats.to_string(float_format=lambda v: f"{v:.3f}"))


if __name__ == "__main__":
    main()
