#!/usr/bin/env python3
"""The label table's colours (classify/labels/label.hpp, `snakesweep keys --labels --json`) stay apart
for every reader: CIELAB distance >= 20 between any two labels for normal vision and under
protanopia, deuteranopia and tritanopia (Machado, Oliveira and Fernandes 2009, severity 1), and
lightness L* steps >= 9 between any two (greyscale print). Also checks itself: the palette the
table had before (meandering and chaotic neighbouring oranges) fails.

    /usr/bin/python3 tests/classify/label_colours.py SNAKESWEEP_BIN
"""
import itertools
import json
import subprocess
import sys

import numpy as np

MACHADO = {
    "normal": np.eye(3),
    "protanopia": np.array([[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]]),
    "deuteranopia": np.array([[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]]),
    "tritanopia": np.array([[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]]),
}
MIN_DISTANCE, MIN_LIGHTNESS_STEP = 20.0, 9.0


def linear(hex_colour):
    c = np.array([int(hex_colour[i:i + 2], 16) / 255 for i in (1, 3, 5)])
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def lab(lin):
    xyz = lin @ np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]).T
    t = xyz / np.array([0.95047, 1.0, 1.08883])
    f = np.where(t > (6 / 29) ** 3, np.cbrt(t), t / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], -1)


def problems(table):
    """What keeps two labels of `table` ({name: colour}) apart too little ("" if nothing)."""
    names = list(table)
    lin = np.array([linear(table[n]) for n in names])
    out = []
    for vision, m in MACHADO.items():
        L = lab(np.clip(lin @ m.T, 0, 1))
        for i, j in itertools.combinations(range(len(names)), 2):
            d = float(np.linalg.norm(L[i] - L[j]))
            if d < MIN_DISTANCE:
                out.append(f"{vision}: {names[i]} and {names[j]} {d:.1f} apart (< {MIN_DISTANCE:g})")
    light = sorted((float(lab(lin[i])[0]), names[i]) for i in range(len(names)))
    for (la, na), (lb, nb) in zip(light, light[1:]):
        if lb - la < MIN_LIGHTNESS_STEP:
            out.append(f"greyscale: {na} and {nb} L* {la:.0f} and {lb:.0f} (< {MIN_LIGHTNESS_STEP:g} apart)")
    return out


def main():
    old = {"stationary": "#bbbbbb", "oscillating": "#56b4e9", "straight": "#009e73", "meandering": "#e69f00",
           "irregular": "#f0e442", "chaotic": "#d55e00", "diverged": "#000000", "error": "#cc79a7"}
    if not problems(old):
        print("label_colours: the check passes the old palette, whose oranges it must refuse")
        return 1
    table = json.loads(subprocess.run([sys.argv[1], "keys", "--labels", "--json"], capture_output=True, text=True,
                                      check=True).stdout)
    names = [lab["name"] for lab in table]
    want = ["stationary", "oscillating", "straight", "meandering", "irregular", "chaotic", "diverged", "error"]
    if names != want:
        print(f"label_colours: labels {names}, expected {want} (physical order)")
        return 1
    found = problems({lab["name"]: lab["colour"] for lab in table})
    for p in found:
        print("label_colours:", p)
    if not all(lab["meaning"] for lab in table) or not any(lab["hatch"] for lab in table if lab["name"] == "irregular"):
        print("label_colours: every label needs a meaning, irregular its hatch")
        return 1
    print(f"label_colours: {len(table)} labels, every pair >= {MIN_DISTANCE:g} apart in 4 visions, L* steps >= "
          f"{MIN_LIGHTNESS_STEP:g}" if not found else f"label_colours: {len(found)} problems")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
