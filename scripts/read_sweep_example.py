#!/usr/bin/env python3
"""How to read a snakesweep file from Python with pandas and xarray (docs/python.md).

    /usr/bin/python3 scripts/read_sweep_example.py OUT.h5 [--run ID]

Prints: the /summary table as a pandas DataFrame (its shape and first rows), the runs per
label with their mean wheel speed, the label of every (k, a) point as a pivot table, the
mean |omega| over the swept parameters as an xarray DataArray, and one run's omega(t) as an
xarray DataArray with its time and wheel coordinates (mean and standard deviation per wheel
after the transient). Exit status 2 if the file is not a snakesweep file.
"""
import argparse
import sys

import h5py
import numpy as np
import pandas as pd
import xarray as xr


def summary_frame(f):
    """/summary as a DataFrame: one row per run, string columns decoded, indexed by run_id."""
    df = pd.DataFrame(f["summary"][:])
    for name in df.columns:
        if df[name].dtype == object:
            df[name] = df[name].str.decode("utf-8")
    return df.set_index("run_id")


def units_of(f):
    """The summary's units, column name -> unit (attributes "units.<column>")."""
    return {k[len("units."):]: v for k, v in f["summary"].attrs.items() if k.startswith("units.")}


def run_omega(f, run_id):
    """omega(t) of one run as an xarray DataArray with dimensions (t, wheel)."""
    g = f["runs"][run_id]
    omega = g["omega"]
    wheels = omega.attrs["columns"].split(",")
    return xr.DataArray(omega[:], dims=("t", "wheel"), coords={"t": g["t"][:], "wheel": wheels},
                        name="omega", attrs={"units": omega.attrs["units"], "run": run_id,
                                             "k": g.attrs["k"], "a": g.attrs["a"]})


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", help="run id for the omega(t) example (default: the first run)")
    a = p.parse_args()
    try:
        f = h5py.File(a.file, "r")
    except OSError as e:
        sys.stderr.write(f"read_sweep_example: cannot open {a.file} as HDF5 ({e})\n")
        sys.exit(2)
    if "summary" not in f:
        sys.stderr.write(f"read_sweep_example: {a.file} is not a snakesweep file (no /summary)\n")
        sys.exit(2)
    with f:
        df = summary_frame(f)
        units = units_of(f)
        swept = [s for s in f.attrs.get("swept", "").split(",") if s]
        print(f"summary: {df.shape[0]} runs x {df.shape[1]} columns; swept: {', '.join(swept) or 'nothing'}")
        print(df[swept + ["status", "mean_abs_omega", "mean_speed"]].head().to_string())

        if "label" in df.columns:
            by_label = df.groupby("label")["mean_abs_omega"].agg(["count", "mean"])
            print(f"\nruns per label, mean |omega| [{units.get('mean_abs_omega', '')}]:")
            print(by_label.to_string())
            if len(swept) >= 2:
                print(f"\nlabel of every ({swept[0]}, {swept[1]}) point:")
                print(df.pivot_table(index=swept[1], columns=swept[0], values="label", aggfunc="first").to_string())

        if swept:
            grid = df.set_index(swept)["mean_abs_omega"].to_xarray()
            grid.attrs["units"] = units.get("mean_abs_omega", "")
            print(f"\nmean |omega| as xarray: dims {dict(grid.sizes)}, max {float(grid.max()):.3f} at "
                  + ", ".join(f"{d} = {float(grid[d][i]):g}" for d, i in
                              zip(grid.dims, np.unravel_index(int(np.nanargmax(grid.values)), grid.shape))))

        run_id = a.run or sorted(f["runs"].keys())[0]
        if run_id not in f["runs"]:
            sys.stderr.write(f"read_sweep_example: {a.file} has no run {run_id}\n")
            sys.exit(2)
        om = run_omega(f, run_id)
        g = f["runs"][run_id]  # the statistics window: stat_from (later than the transient if stopped early)
        steady = om.sel(t=slice(float(g.attrs.get("stats.stat_from", g.attrs["transient"])), None))
        print(f"\nrun {run_id} (k = {om.attrs['k']:g}, a = {om.attrs['a']:g}): omega {dict(om.sizes)} [{om.attrs['units']}]")
        stats = pd.DataFrame({"mean": steady.mean("t").values, "std": steady.std("t").values}, index=om.wheel.values)
        print(stats.to_string(float_format=lambda v: f"{v:.3f}"))


if __name__ == "__main__":
    main()
