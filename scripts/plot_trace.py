#!/usr/bin/python3
"""Top-down ground trace of one run, like the paper's screenshots: the paths of the head and of
the last car, the cars drawn to scale (body disc and its two wheels) at chosen times, walls
where they stand, boxes where they started (dashed) and where they ended up, ramps (the ground's height shaded, foot lines dashed), the slope's
uphill direction.

    scripts/plot_trace.py FILE.h5 [--run 000000] [--at 10,20,30] [--cars-every 1] -o PICTURE.png   (or .svg)

--at: times (s) at which the train is drawn (default: five times spread over the run).
Needs the run's `pose` dataset (recorded since format version 1 with poses). Prints the
picture's number of distinct colours. Exit status 2 for bad input.
"""
import argparse
import os
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from plot_common import (add_figure_options, draw_ramps, fail, objects, per_car, read_run_poses, rectangle, save_figure,  # noqa: E402
                         legend_beside, subplots, title_width)

WHO = "plot_trace"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", default=None, help="run id under /runs (default: the first)")
    p.add_argument("--at", default=None, help="comma-separated times (s) at which the train is drawn")
    p.add_argument("-o", "--output", required=True)
    add_figure_options(p)
    a = p.parse_args()
    run_id, r = read_run_poses(a.file, a.run, WHO)
    t, pose, box_pose, attrs = r["t"], r["pose"], r["box_pose"], r["attrs"]
    cars = pose.shape[1] // 3
    body_r = per_car(r, "body_radius", cars)
    wheel_r = per_car(r, "wheel_radius", cars)
    wheel_w = per_car(r, "wheel_width", cars)
    if a.at:
        try:
            times = [float(v) for v in a.at.split(",")]
        except ValueError:
            fail(WHO, f"--at: expected comma-separated seconds, got '{a.at}'")
    else:
        times = list(np.linspace(t[0], t[-1], 5))
    # The figure's shape follows the path's (a long straight run is a wide, low picture).
    span_x = np.ptp(pose[:, 0::3]) + 4 * max(body_r)
    span_y = np.ptp(pose[:, 1::3]) + 4 * max(body_r)
    low = 3.5 if a.size != "one-column" else 6.5  # a column is narrow: room for the title and the legend under it
    fig, ax = subplots(a, (9, float(np.clip(9 * span_y / span_x + 1.5, low, 8.5))))
    ax.plot(pose[:, 0], pose[:, 1], color="#0072b2", lw=1, label="head")
    ax.plot(pose[:, 3 * (cars - 1)], pose[:, 3 * (cars - 1) + 1], color="#e69f00", lw=1, label="last car")
    shades = plt.cm.Greys(np.linspace(0.45, 0.95, len(times)))
    for tt, shade in zip(times, shades):
        i = int(np.argmin(np.abs(t - tt)))
        for c in range(cars):
            x, y, yaw = pose[i, 3 * c:3 * c + 3]
            ax.add_patch(Circle((x, y), body_r[c], color=shade, alpha=0.8))
            lateral = body_r[c] + wheel_w[c] / 2
            for side in (1, -1):
                wx, wy = x - side * lateral * np.sin(yaw), y + side * lateral * np.cos(yaw)
                ax.add_patch(Polygon(rectangle(wx, wy, yaw, 2 * wheel_r[c], wheel_w[c]), color="k"))
        ax.annotate(f"{t[i]:.0f} s", (pose[i, 0], pose[i, 1]), xytext=(6, 6), textcoords="offset points", fontsize=8)
    for w in objects(r, "walls"):  # x, y, length, angle, thickness, height
        ax.add_patch(Polygon(rectangle(w[0], w[1], w[3], w[2], w[4]), color="#555555"))
    for b, box in enumerate(objects(r, "boxes")):  # x, y, angle, size_x, size_y, size_z, mass
        ax.add_patch(Polygon(rectangle(box[0], box[1], box[2], box[3], box[4]), fill=False, ls="--", ec="#d55e00"))
        if box_pose is not None and box_pose.shape[1] >= 3 * (b + 1):
            bx, by, byaw = box_pose[-1, 3 * b:3 * b + 3]
            ax.add_patch(Polygon(rectangle(bx, by, byaw, box[3], box[4]), color="#d55e00"))
            ax.plot(box_pose[:, 3 * b], box_pose[:, 3 * b + 1], color="#d55e00", lw=0.8)
    slope = float(attrs.get("slope", 0.0))
    if slope != 0:
        ax.annotate("", xy=(0.95, 0.05), xytext=(0.80, 0.05), xycoords="axes fraction",
                    arrowprops=dict(arrowstyle="->", lw=2))
        ax.text(0.80, 0.08, f"uphill ({100 * slope:.0f} %)", transform=ax.transAxes, fontsize=8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.apply_aspect()
    draw_ramps(ax, r)  # ground height and foot lines, over the extent just set
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    legend_beside(ax, a, fontsize=8)
    ax.set_title(textwrap.fill(f"{os.path.basename(a.file)}: run {run_id}, cars drawn at the times marked", title_width(a)),
                 fontsize=9)
    save_figure(fig, a, WHO)


if __name__ == "__main__":
    main()
