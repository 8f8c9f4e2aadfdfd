"""Shared by the plotting scripts: read a table that a snakesweep command wrote, save a
matplotlib figure and say how many distinct colours it has (the scripts' tests check that a
picture is not blank)."""
import sys

import numpy as np


def read_tsv(path, who, looks_right, what):
    """The comment lines (without '#'), the header and the rows of a TSV table; exits with
    status 2 and one line if it cannot be read or looks_right(header) is false."""
    try:
        with open(path) as f:
            lines = [line.rstrip("\n") for line in f]
    except OSError as e:
        sys.stderr.write(f"{who}: cannot read {path}: {e.strerror}\n")
        sys.exit(2)
    except UnicodeDecodeError:
        sys.stderr.write(f"{who}: {path} is not {what} (not text)\n")
        sys.exit(2)
    comments = [line[1:].strip() for line in lines if line.startswith("#")]
    rows = [line.split("\t") for line in lines if line and not line.startswith("#")]
    if not rows or not looks_right(rows[0]):
        sys.stderr.write(f"{who}: {path} is not {what}\n")
        sys.exit(2)
    return comments, rows[0], rows[1:]


def save_and_count(fig, path, who, dpi=120):
    """Saves `fig` to `path` (PNG or SVG by its suffix) and prints "who: path: N distinct colours"."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    fig.canvas.draw()
    pixels = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].reshape(-1, 3)
    n = len(np.unique(pixels, axis=0))
    print(f"{who}: {path}: {n} distinct colours")
    return n


def open_sweep(path, who):
    """A snakesweep HDF5 file opened with h5py; exits with status 2 and one line if it is
    missing, not HDF5, or not a snakesweep file (no /summary)."""
    import h5py

    try:
        f = h5py.File(path, "r")
    except OSError as e:
        sys.stderr.write(f"{who}: cannot open {path} as HDF5 ({e})\n")
        sys.exit(2)
    if "summary" not in f or "format_version" not in f.attrs:
        sys.stderr.write(f"{who}: {path} is not a snakesweep file (no /summary or format_version)\n")
        sys.exit(2)
    return f


def fail(who, message):
    """One line on stderr and exit status 2 (bad input)."""
    sys.stderr.write(f"{who}: {message}\n")
    sys.exit(2)
