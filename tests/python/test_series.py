"""snakesweep.series on numpy arrays gives what `snakesweep series FILE --json` gives on the
same numbers written as CSV: one column and several (the multivariate path)."""
import json
import os
import unittest

import numpy as np

import snakesweep
from common import cli, scratch


def logistic(n, r=3.9, x=0.4):
    out = np.empty(n)
    for i in range(n):
        x = r * x * (1 - x)
        out[i] = x
    return out


class Series(unittest.TestCase):
    def test_the_same_result_as_the_command_line(self):
        d = scratch()
        t = np.arange(6000) * 0.01
        data = {"x": np.sin(2 * np.pi * 1.3 * t), "y": logistic(6000), "z": np.cos(2 * np.pi * 0.7 * t) + 0.1 * logistic(6000)}
        csv = os.path.join(d, "s.csv")
        with open(csv, "w") as f:
            f.write("t,x,y,z\n")
            for i in range(len(t)):
                f.write(",".join(repr(float(v)) for v in (t[i], data["x"][i], data["y"][i], data["z"][i])) + "\n")
        for name in ("x", "y"):
            with self.subTest(column=name):
                want = json.loads(cli("series", csv, "--column", name, "--dt", 0.01, "--json").stdout)
                got = snakesweep.series(data[name], 0.01, name)
                self.assertEqual(got, want)
        want = json.loads(cli("series", csv, "--columns", "x,z", "--dt", 0.01, "--json").stdout)
        got = snakesweep.series(np.c_[data["x"], data["z"]], 0.01, ["x", "z"])
        self.assertEqual(got, want)
        self.assertEqual(snakesweep.series(data["y"], 1.0)["label"], "chaotic")

    def test_bad_input_raises_value_error(self):
        with self.assertRaises(ValueError):
            snakesweep.series(np.zeros((3, 3, 3)), 0.1)
        with self.assertRaises(ValueError):
            snakesweep.series(np.sin(np.arange(1000)), 0)
        with self.assertRaises(ValueError):
            snakesweep.series(np.ones(5), 0.1)  # too short
        x = np.sin(np.arange(2000) * 0.1)
        # real numbers only: a complex array lost its imaginary part, strings were parsed
        with self.assertRaisesRegex(ValueError, "expected an array of real numbers, got dtype complex128"):
            snakesweep.series(x + 1j * x, 0.1)
        with self.assertRaisesRegex(ValueError, "got dtype <U"):
            snakesweep.series(np.array(["1", "2"] * 500), 0.1)
        with self.assertRaisesRegex(ValueError, "got dtype object"):
            snakesweep.series(x.astype(object), 0.1)
        # names: one per column, each once
        with self.assertRaisesRegex(ValueError, "'a' is given twice"):
            snakesweep.series(np.c_[x, np.cos(x)], 0.1, columns=["a", "a"])
        with self.assertRaisesRegex(ValueError, "2 columns, but 1 names"):
            snakesweep.series(np.c_[x, np.cos(x)], 0.1, columns=["a"])
        with self.assertRaisesRegex(ValueError, "one column, got 2 names"):
            snakesweep.series(x, 0.1, columns=["a", "b"])
        self.assertEqual(snakesweep.series([float(v) for v in x], 0.1)["label"], snakesweep.series(x, 0.1)["label"])


if __name__ == "__main__":
    unittest.main()
