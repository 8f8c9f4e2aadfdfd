#!/usr/bin/python3
"""omega(t) of chosen wheels of chosen runs (like the paper's time-series figure), each with
its power spectrum beside it, from a snakesweep HDF5 file.

    scripts/plot_series.py OUT.h5 --run 000003 [--run 000007 ...] [--wheels 0,-2] [--last 10]
                           [--dataset omega] -o PICTURE.png   (or .svg)

--wheels: column indices of the dataset (negative from the end; 0 = first car's left wheel,
-2 = last car's left wheel). The spectrum is of the whole stretch after the run's transient.
Prints the picture's number of distinct colours. Exit status 2 for bad input.
"""
import argparse
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from plot_common import add_figure_options, fail, legend_beside, open_sweep, run_id_of, save_figure, subplots, title_width  # noqa: E402

WHO = "plot_series"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", action="append", help="run id under /runs (repeatable; default: the first)")
    p.add_argument("--wheels", default="0,-2", help="comma-separated column indices")
    p.add_argument("--dataset", default="omega", help="a 2-D dataset of the run (omega, phi, x, joint_yaw, ...)")
    p.add_argument("--last", type=float, default=10.0, help="seconds of the time series shown (end of the run)")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    try:
        wheels = [int(w) for w in a.wheels.split(",")]
    except ValueError:
        fail(WHO, f"--wheels {a.wheels}: expected comma-separated integers")
    sweep = open_sweep(a.file, WHO)
    ids = [run_id_of(r, WHO) for r in a.run] if a.run else sorted(sweep.runs)[:1]
    data, labels = [], {}
    for rid in ids:
        run = f"{rid:06d}"
        if rid not in sweep.runs:
            fail(WHO, f"{a.file} has no run {run} (runs: {', '.join(f'{i:06d}' for i in sorted(sweep.runs)[:8])} ...)")
        rec = sweep.runs[rid]
        d = rec.arrays.get(a.dataset)
        if d is None or d.ndim != 2:
            fail(WHO, f"run {run} has no 2-D dataset {a.dataset}")
        cols = rec.columns.get(a.dataset, [])
        for w in wheels:
            if not -d.shape[1] <= w < d.shape[1]:
                fail(WHO, f"run {run}: {a.dataset} has {d.shape[1]} columns, no column {w}")
        # where the run's statistics begin (later than the transient for a run stopped early)
        transient = float(rec.attrs.get("stats.stat_from", rec.attrs.get("transient", 0.0)))
        data.append((run, rec.arrays["t"], d, cols, transient, dict(rec.attrs)))
        # the dataset's units: one for all columns ("rad/s") or one per column ("m,m,rad"); the
        # axis says them where the columns shown share one
        per = (rec.units.get(a.dataset, "") or "").split(",")
        shown_units = {per[w] if len(per) == d.shape[1] else per[0] for w in wheels}
        unit = shown_units.pop() if len(shown_units) == 1 else ""
        if rec.labels.get("label"):
            labels[run] = rec.labels["label"]
    # a paper's column is narrow: taller rows there, so that the titles and labels fit
    fig, ax = subplots(a, (10, 2.6 * len(data)) if a.size == "screen" else (6, 4.2 * len(data)), len(data), 2, squeeze=False,
                       gridspec_kw={"width_ratios": [2, 1]})
    for row, (run, t, d, cols, transient, attrs) in enumerate(data):
        shown = t >= t[-1] - a.last
        steady = t >= transient
        dt = t[1] - t[0] if len(t) > 1 else 1.0
        for w in wheels:
            name = cols[w] if len(cols) == d.shape[1] else f"column {w}"
            ax[row, 0].plot(t[shown], d[shown, w], lw=0.9, label=name)
            y = d[steady, w] - d[steady, w].mean()
            if len(y) > 8:
                power = np.abs(np.fft.rfft(y * np.hanning(len(y)))) ** 2
                freq = np.fft.rfftfreq(len(y), dt)
                ax[row, 1].semilogy(freq[1:], power[1:] + 1e-30, lw=0.8, label=name)
        k, aa = attrs.get("k", float("nan")), attrs.get("a", float("nan"))
        title = f"run {run}: k = {k:.3g}, a = {aa:.3g}" + (f", {labels[run]}" if run in labels else "")
        ax[row, 0].set_title(textwrap.fill(title, title_width(a) // 2 + 8), fontsize=9)
        ax[row, 0].set_xlabel("t [s]")
        ax[row, 0].set_ylabel(a.dataset + (f" [{unit}]" if unit and unit != "1" else ""))
        legend_beside(ax[row, 0], a, fontsize=7)
        ax[row, 1].set_xlabel("f [Hz]")
        # |FFT|^2 of the Hann-windowed series (not a density): the units of the data squared
        ax[row, 1].set_ylabel("|FFT|$^2$ [(" + unit + ")$^2$]" if unit and unit != "1" else "|FFT|$^2$")
        ax[row, 1].set_title("spectrum after the transient" if a.size != "one-column" else "spectrum", fontsize=9)
    save_figure(fig, a, WHO)


if __name__ == "__main__":
    main()
