"""snakesweep.simulate gives the record `snakesweep simulate` writes, bit for bit, and refuses
bad keys and values with the config reader's message."""
import os
import unittest

import h5py
import numpy as np

import snakesweep
from common import cli, scratch


def cli_record(path):
    with h5py.File(path, "r") as f:
        g = f["runs"]["000000"]
        return {name: g[name][()] for name in g}, dict(g.attrs)


class Simulate(unittest.TestCase):
    def test_the_same_record_as_the_command_line(self):
        d = scratch()
        cases = [
            (dict(cars=2, k=1.5, a=1.2, duration=5),
             ["--cars", 2, "--k", 1.5, "--a", 1.2, "--duration", 5]),
            (dict(cars=3, car_k=[2, 0.5, 2], slope=0.02, seed=3, duration=4, transient=1,
                  walls=[{"x": 2, "y": 0, "length": 3, "angle": 1.5708}], boxes=[{"x": 1, "y": 0.5, "angle": 0}]),
             ["--cars", 3, "--car-k", "2,0.5,2", "--slope", 0.02, "--seed", 3, "--duration", 4, "--transient", 1,
              "--wall", "2,0,3,1.5708", "--box", "1,0.5,0"]),
            (dict(cars=1, preset="reference", duration=2),
             ["--cars", 1, "--preset", "reference", "--duration", 2]),
        ]
        for n, (params, flags) in enumerate(cases):
            with self.subTest(params=params):
                path = os.path.join(d, f"run{n}.h5")
                cli("simulate", *flags, "-o", path, "-q")
                arrays, attrs = cli_record(path)
                r = snakesweep.simulate(**params)
                self.assertEqual(r.status, "ok")
                self.assertEqual(r.hash, attrs["record_hash"])
                self.assertEqual(sorted(r.arrays), sorted(arrays))
                for name, a in arrays.items():
                    self.assertEqual(r.arrays[name].dtype, a.dtype, name)
                    self.assertEqual(r.arrays[name].shape, a.shape, name)
                    self.assertTrue(np.array_equal(r.arrays[name], a, equal_nan=True), name)
                self.assertEqual(r.units["omega"], "rad/s")
                self.assertTrue(np.array_equal(r.omega, r.arrays["omega"]))
                with h5py.File(path, "r") as f:  # the summary row as the file has it
                    row = f["summary"][0]
                for key in ("mean_omega", "mean_speed", "status", "k"):
                    other = row[key].decode() if isinstance(row[key], bytes) else row[key]
                    self.assertTrue(r.summary[key] == other or (r.summary[key] != r.summary[key] and other != other), key)
                for key, value in r.attrs.items():  # every attribute as the file has it, but timings
                    if key.endswith(("_time", "_seconds")):
                        continue
                    other = attrs[key].decode() if isinstance(attrs[key], bytes) else attrs[key]
                    self.assertTrue(value == other or (value != value and other != other), key)

    def test_the_default_transient_is_that_of_simulate(self):
        r = snakesweep.simulate(cars=1, duration=3)
        self.assertAlmostEqual(r.attrs["transient"], 2.0)

    def test_bad_keys_and_values_raise_value_error_with_the_config_message(self):
        d = scratch()
        for params, toml, expected in (
                (dict(k=-1), "k = -1", "key 'k': must be >= 0 and <= 1e+06, got -1"),
                (dict(kk=1), "kk = 1", "key 'kk': unknown parameter; did you mean 'k'?"),
                (dict(cars=2, car_k=[1, 2, 3]), "cars = 2\ncar_k = [1, 2, 3]", "key 'car_k'"),
                (dict(k="soft"), 'k = "soft"', "key 'k'"),
                (dict(walls=[{"x": 1, "lenght": 2}]), None, "lenght"),
                (dict(preset="quick"), None, "unknown preset 'quick'")):
            with self.subTest(params=params):
                with self.assertRaises(ValueError) as e:
                    snakesweep.simulate(**params)
                self.assertIn(expected, str(e.exception))
                if toml:  # the command line reading the same key in a config says the same
                    cfg = os.path.join(d, "bad.toml")
                    with open(cfg, "w") as f:
                        f.write(f"[fixed]\n{toml}\n")
                    r = cli("run", cfg, "-o", os.path.join(d, "bad.h5"), check=False)
                    self.assertEqual(r.returncode, 2)
                    self.assertIn(str(e.exception), r.stderr.replace("key 'fixed.", "key '"))

    def test_help_lists_every_key_with_units(self):
        doc = snakesweep.simulate.__doc__
        for k in snakesweep.keys():
            self.assertIn(f"    {k['name']}", doc)
        self.assertIn("k [N] = 2: spring constant k of the simulated rod", doc)
        self.assertIn("car_k [N]: the same per car", doc)


if __name__ == "__main__":
    unittest.main()
