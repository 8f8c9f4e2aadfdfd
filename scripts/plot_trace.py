#!/usr/bin/python3
"""Top-down ground trace of one run, like the paper's screenshots: the paths of the head and of
the last car, the cars drawn to scale (body disc and its two wheels) at chosen times, walls
where they stand, boxes where they started (dashed) and where they ended up, ramps (the ground's height shaded, foot lines dashed), the slope's
uphill direction.

    scripts/plot_trace.py FILE.h5 [--run 000000] [--at 10,20,30] [--cars-every 1] -o PICTURE.png   (or .svg)

--at: times (s) at which the train is drawn (default: five times spread over the run).
--snapshots: where the path is long against the train (over 25 train lengths, e.g. 200 m
of straight run for a 1 m train) the cars drawn to scale would be dots: the trace then marks
the head at each time (numbered) and a row of panels under it shows the train at those
times, each at one common readable scale (`auto`, the default; `on` always, `off` never).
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


SNAPSHOT_RATIO = 25  # path span over train length above which the cars are drawn in panels


def draw_train(ax, pose_row, cars, body_r, wheel_r, wheel_w, shade):
    """The train at one instant, to scale: each car's body disc and its two wheels."""
    for c in range(cars):
        x, y, yaw = pose_row[3 * c:3 * c + 3]
        ax.add_patch(Circle((x, y), body_r[c], color=shade, alpha=0.8))
        lateral = body_r[c] + wheel_w[c] / 2
        for side in (1, -1):
            wx, wy = x - side * lateral * np.sin(yaw), y + side * lateral * np.cos(yaw)
            ax.add_patch(Polygon(rectangle(wx, wy, yaw, 2 * wheel_r[c], wheel_w[c]), color="k"))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", default=None, help="run id under /runs (default: the first)")
    p.add_argument("--at", default=None, help="comma-separated times (s) at which the train is drawn")
    p.add_argument("--snapshots", choices=["auto", "on", "off"], default="auto",
                   help="the train in panels under the trace (auto: where the path is long against the train)")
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
    index = [int(np.argmin(np.abs(t - tt))) for tt in times]
    # The train's length: the largest head-to-tail distance at the times drawn, plus a body.
    length = max(float(np.hypot(pose[i, 0] - pose[i, 3 * (cars - 1)], pose[i, 1] - pose[i, 3 * (cars - 1) + 1]))
                 for i in index) + 2 * max(body_r)
    # The figure's shape follows the path's (a long straight run is a wide, low picture).
    span_x = np.ptp(pose[:, 0::3]) + 4 * max(body_r)
    span_y = np.ptp(pose[:, 1::3]) + 4 * max(body_r)
    snapshots = a.snapshots == "on" or (a.snapshots == "auto" and max(span_x, span_y) > SNAPSHOT_RATIO * length)
    low = 3.5 if a.size != "one-column" else 6.5  # a column is narrow: room for the title and the legend under it
    height = float(np.clip(9 * span_y / span_x + 1.5, low, 8.5))
    shades = plt.cm.Greys(np.linspace(0.45, 0.95, len(times)))
    if snapshots:
        panel = 9 / max(len(times), 1) + (0.9 if a.size == "one-column" else 0.6)  # inches, a square panel and its title
        fig, grid = subplots(a, (9, height + panel), 2, len(times), paper_aspect=(height + 2.2 * panel) / 9,
                             gridspec_kw={"height_ratios": [height, panel]}, squeeze=False)
        for cell in grid[0]:
            cell.remove()
        ax = fig.add_subplot(grid[0, 0].get_gridspec()[0, :])
        strip = list(grid[1])
    else:
        fig, ax = subplots(a, (9, height))
        strip = []
    ax.plot(pose[:, 0], pose[:, 1], color="#0072b2", lw=1.2, label="head")
    ax.plot(pose[:, 3 * (cars - 1)], pose[:, 3 * (cars - 1) + 1], color="#e69f00", lw=1, ls="--", label="last car")
    for n, (i, shade) in enumerate(zip(index, shades), 1):
        if snapshots:
            ax.plot(pose[i, 0], pose[i, 1], "o", color=shade, mec="k", ms=6, zorder=4)
            ax.annotate(f"{n}", (pose[i, 0], pose[i, 1]), xytext=(5, 5), textcoords="offset points", fontsize=8)
        else:
            draw_train(ax, pose[i], cars, body_r, wheel_r, wheel_w, shade)
            ax.annotate(f"{t[i]:.0f} s", (pose[i, 0], pose[i, 1]), xytext=(6, 6), textcoords="offset points", fontsize=8)
    # one common window for every panel: the train's length with a margin, centred on the train
    half = 0.75 * length
    for n, (cell, i, shade) in enumerate(zip(strip, index, shades), 1):
        xs, ys = pose[i, 0::3], pose[i, 1::3]
        cx, cy = 0.5 * (xs.min() + xs.max()), 0.5 * (ys.min() + ys.max())
        near = (np.abs(pose[:, 0] - cx) < 2 * half) & (np.abs(pose[:, 1] - cy) < 2 * half)
        cell.plot(np.where(near, pose[:, 0], np.nan), np.where(near, pose[:, 1], np.nan), color="#0072b2", lw=0.8,
                  zorder=0.5)  # the head's path under the cars
        draw_train(cell, pose[i], cars, body_r, wheel_r, wheel_w, shade)
        cell.set_xlim(cx - half, cx + half)
        cell.set_ylim(cy - half, cy + half)
        cell.set_aspect("equal", adjustable="box")
        cell.set_xticks([])
        cell.set_yticks([])
        cell.set_title(f"{n}: {t[i]:.0f} s", fontsize=7)
    if strip:
        strip[0].set_xlabel(f"{2 * half:.2g} m across", fontsize=7)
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
    what = "the head at the times numbered, the train at them below" if snapshots else "cars drawn at the times marked"
    ax.set_title(textwrap.fill(f"{os.path.basename(a.file)}: run {run_id}, {what}", title_width(a)), fontsize=9)
    if snapshots:
        print(f"{WHO}: the train drawn in {len(strip)} panels ({max(span_x, span_y):.3g} m of path, "
              f"a {length:.2g} m train)")
    save_figure(fig, a, WHO)


if __name__ == "__main__":
    main()
