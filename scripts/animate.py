#!/usr/bin/python3
"""A movie of one run, seen from above: the cars drawn to scale as they move (the view follows
the train), walls, boxes and ramps, the head's recent path, and in a corner the time, omega of the
head car's left wheel and the run's label.

    scripts/animate.py FILE.h5 [--run 000000] [--speed 1] [--fps 20] [--from 0] [--to END] -o run.gif   (or .mp4: ffmpeg, installed by scripts/setup.sh)

--speed: simulated seconds per second of movie (1: real time). Needs the run's `pose`
dataset. Prints the number of frames written. Exit status 2 for bad input.
"""
import argparse
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from plot_common import draw_ramps, fail, objects, per_car, read_run_poses, rectangle  # noqa: E402

WHO = "animate"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file")
    p.add_argument("--run", default=None)
    p.add_argument("--speed", type=float, default=1.0, help="simulated seconds per movie second")
    p.add_argument("--fps", type=int, default=20)
    p.add_argument("--from", dest="t0", type=float, default=None, help="start time (s)")
    p.add_argument("--to", dest="t1", type=float, default=None, help="end time (s)")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    if not (a.speed > 0) or a.fps < 1:
        fail(WHO, "--speed must be > 0 and --fps >= 1")
    if not (a.output.endswith(".gif") or a.output.endswith(".mp4")):
        fail(WHO, f"{a.output}: the movie must be a .gif or an .mp4")
    if a.output.endswith(".mp4") and not shutil.which("ffmpeg"):
        fail(WHO, "an .mp4 needs ffmpeg (not installed); write a .gif")
    run_id, r = read_run_poses(a.file, a.run, WHO)
    t, pose, omega, box_pose, attrs, label = r["t"], r["pose"], r["omega0"], r["box_pose"], r["attrs"], r["label"]
    if len(t) < 2:
        fail(WHO, f"{a.file}: run {run_id} has too few samples")
    t0 = t[0] if a.t0 is None else a.t0
    t1 = t[-1] if a.t1 is None else a.t1
    if not (t[0] <= t0 < t1 <= t[-1] + 1e-9):
        fail(WHO, f"--from/--to must lie in [{t[0]:g}, {t[-1]:g}] s with from < to")
    frames = np.arange(t0, t1 + 1e-9, a.speed / a.fps)
    index = np.clip(np.searchsorted(t, frames), 0, len(t) - 1)
    cars = pose.shape[1] // 3
    body_r = per_car(r, "body_radius", cars)
    wheel_r = per_car(r, "wheel_radius", cars)
    wheel_w = per_car(r, "wheel_width", cars)
    span = 0.6 + 0.25 * cars  # m, half width of the view
    fig, ax = plt.subplots(figsize=(5, 5))
    ax.set_aspect("equal")
    ax.set_xlim(pose[:, 0::3].min() - span, pose[:, 0::3].max() + span)  # the ground under the whole path
    ax.set_ylim(pose[:, 1::3].min() - span, pose[:, 1::3].max() + span)
    draw_ramps(ax, r)
    for w in objects(r, "walls"):
        ax.add_patch(Polygon(rectangle(w[0], w[1], w[3], w[2], w[4]), color="#555555"))
    box_specs = objects(r, "boxes")
    boxes = [ax.add_patch(Polygon(rectangle(b[0], b[1], b[2], b[3], b[4]), color="#d55e00")) for b in box_specs]
    path, = ax.plot([], [], color="#0072b2", lw=1)
    bodies = [ax.add_patch(Circle((0, 0), body_r[c], color="0.35")) for c in range(cars)]
    wheels = [[ax.add_patch(Polygon(rectangle(0, 0, 0, 2 * wheel_r[c], wheel_w[c]), color="k")) for _ in (1, -1)]
              for c in range(cars)]
    info = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=8, family="monospace",
                   bbox=dict(facecolor="white", alpha=0.8, lw=0))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")

    def draw(n):
        i = index[n]
        for c in range(cars):
            x, y, yaw = pose[i, 3 * c:3 * c + 3]
            bodies[c].center = (x, y)
            lateral = body_r[c] + wheel_w[c] / 2
            for k, side in enumerate((1, -1)):
                wx, wy = x - side * lateral * np.sin(yaw), y + side * lateral * np.cos(yaw)
                wheels[c][k].set_xy(rectangle(wx, wy, yaw, 2 * wheel_r[c], wheel_w[c]))
        for b, patch in enumerate(boxes):
            if box_pose is not None and box_pose.shape[1] >= 3 * (b + 1):
                bx, by, byaw = box_pose[i, 3 * b:3 * b + 3]
                patch.set_xy(rectangle(bx, by, byaw, box_specs[b][3], box_specs[b][4]))
        back = max(0, i - int(10 / max(t[1] - t[0], 1e-9)))  # the last 10 s of the head's path
        path.set_data(pose[back:i + 1, 0], pose[back:i + 1, 1])
        cx, cy = pose[i, 0::3].mean(), pose[i, 1::3].mean()
        ax.set_xlim(cx - span, cx + span)
        ax.set_ylim(cy - span, cy + span)
        info.set_text(f"t = {t[i]:7.2f} s\nomega = {omega[i]:6.1f} rad/s" + (f"\n{label}" if label else ""))
        return []

    anim = FuncAnimation(fig, draw, frames=len(frames), blit=False)
    writer = FFMpegWriter(fps=a.fps) if a.output.endswith(".mp4") else PillowWriter(fps=a.fps)
    anim.save(a.output, writer=writer, dpi=80)
    print(f"{WHO}: {a.output}: {len(frames)} frames")


if __name__ == "__main__":
    main()
