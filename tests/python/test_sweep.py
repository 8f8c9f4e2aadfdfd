"""snakesweep.run makes the file `snakesweep run` makes (from a path or a dict), reports its
progress, keeps the finished runs when stopped by Ctrl-C and resumes; snakesweep.keys() is
the parameter table `snakesweep keys` prints."""
import os
import signal
import unittest

import h5py
import numpy as np

import snakesweep
from common import cli, scratch

CONFIG = {"name": "py", "fixed": {"cars": 2, "duration": 2, "transient": 1}, "vary": {"k": [0.2, 2], "a": [1, 1.5]}}
TOML = 'name = "py"\n\n[fixed]\ncars = 2\nduration = 2\ntransient = 1\n\n[vary]\nk = [0.2, 2]\na = [1, 1.5]\n'


def contents(path):
    """Per run: the record hash, the label and the summary's values but the wall time."""
    with h5py.File(path, "r") as f:
        s = f["summary"][:]
        names = [n for n in s.dtype.names if n != "wall_time"]
        rows = {int(r["run_id"]): tuple(r[n] for n in names) for r in s}
        hashes = {k: f["runs"][k].attrs["record_hash"] for k in f["runs"]}
        return rows, hashes, f.attrs["config_hash"]


class Sweep(unittest.TestCase):
    def test_a_sweep_from_a_dict_or_a_path_is_the_command_line_file(self):
        d = scratch()
        cfg = os.path.join(d, "py.toml")
        with open(cfg, "w") as f:
            f.write(TOML)
        cli("run", cfg, "-o", os.path.join(d, "cli.h5"), "-q")
        seen = []
        r = snakesweep.run(CONFIG, os.path.join(d, "dict.h5"), threads=2, progress=lambda *a: seen.append(a))
        self.assertEqual((r["planned"], r["done"], r["failed"], r["labelled"]), (4, 4, 0, True))
        self.assertEqual(sorted(n for n, _, _ in seen), [1, 2, 3, 4])
        self.assertTrue(all(total == 4 for _, total, _ in seen))
        # failed counts the failed runs so far (an int, as the command line's progress line)
        self.assertTrue(all(type(f) is int and f == 0 for _, _, f in seen))
        # an existing output: the message names Python's keywords, not the command line's flags
        with self.assertRaises(ValueError) as e:
            snakesweep.run(CONFIG, os.path.join(d, "dict.h5"))
        self.assertIn("force=True", str(e.exception))
        self.assertIn("resume=True", str(e.exception))
        self.assertNotIn("--force", str(e.exception))
        snakesweep.run(cfg, os.path.join(d, "path.h5"), threads=1)
        rows, hashes, _ = contents(os.path.join(d, "cli.h5"))
        for other in ("dict.h5", "path.h5"):
            r2, h2, _ = contents(os.path.join(d, other))
            self.assertEqual(h2, hashes, other)
            for run_id, row in rows.items():
                self.assertEqual(len(row), len(r2[run_id]))
                for a, b in zip(row, r2[run_id]):
                    self.assertTrue(a == b or (isinstance(a, float) and np.isnan(a) and np.isnan(b)), (other, run_id))
        with self.assertRaises(ValueError):  # an existing file without force or resume
            snakesweep.run(CONFIG, os.path.join(d, "dict.h5"))
        with self.assertRaises(ValueError) as e:
            snakesweep.run({"fixed": {"k": -1}}, os.path.join(d, "bad.h5"))
        self.assertIn("key 'fixed.k': must be >= 0", str(e.exception))

    def test_ctrl_c_keeps_the_finished_runs_and_resume_completes(self):
        d = scratch()
        out = os.path.join(d, "stop.h5")
        config = {"fixed": {"cars": 1, "duration": 2, "transient": 1}, "vary": {"k": [0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4]}}

        def stop_after_two(done, total, failed):
            if done == 2:
                os.kill(os.getpid(), signal.SIGINT)

        with self.assertRaises(KeyboardInterrupt):
            snakesweep.run(config, out, threads=1, progress=stop_after_two)
        with h5py.File(out, "r") as f:
            kept = len(f["summary"])
        self.assertGreaterEqual(kept, 2)
        self.assertLess(kept, 8)
        r = snakesweep.run(config, out, threads=1, resume=True)
        self.assertEqual((r["skipped"], r["done"]), (kept, 8 - kept))

    def test_shards_and_a_dry_run(self):
        d = scratch()
        plan = snakesweep.run(CONFIG, os.path.join(d, "plan.h5"), dry_run=True, shard=(1, 2))
        self.assertEqual(list(plan["runs"]), [1, 3])
        self.assertEqual(plan["estimate_from"], 2)
        self.assertGreater(plan["core_seconds"], 0)
        self.assertFalse(os.path.exists(os.path.join(d, "plan.h5")))  # nothing written
        r = snakesweep.run(CONFIG, os.path.join(d, "s1.h5"), shard=(1, 2))
        self.assertEqual(r["done"], 2)
        snakesweep.run(CONFIG, os.path.join(d, "s0.h5"), shard=(0, 2))
        cli("merge", os.path.join(d, "s0.h5"), os.path.join(d, "s1.h5"), "-o", os.path.join(d, "all.h5"))
        cli("run", self._toml(d), "-o", os.path.join(d, "cli.h5"), "-q")
        self.assertEqual(contents(os.path.join(d, "all.h5"))[1], contents(os.path.join(d, "cli.h5"))[1])
        with self.assertRaises(ValueError):
            snakesweep.run(CONFIG, os.path.join(d, "bad.h5"), shard=(2, 2))

    def test_a_huge_grid_is_refused_from_its_axes_sizes(self):
        # 1e12 runs: refused at once with the count and a cost (it grew past 16 GB in 10 s)
        d = scratch()
        huge = {"fixed": {"duration": 20, "transient": 5},
                "vary": {"k": {"from": 0, "to": 20, "num": 1000000}, "a": {"from": 0.1, "to": 1, "num": 1000000}}}
        out = os.path.join(d, "huge.h5")
        for kw in ({}, {"dry_run": True}, {"max_runs": 10_000_000}):
            with self.assertRaisesRegex(ValueError, "the grid has 1000000000000 runs \\(about .* core-years"):
                snakesweep.run(huge, out, **kw)
        with self.assertRaisesRegex(ValueError, "to run them: max_runs=N"):
            snakesweep.run(huge, out)
        for bad in (0, 10_000_001):
            with self.assertRaisesRegex(ValueError, "max_runs"):
                snakesweep.run(CONFIG, out, max_runs=bad)
        # a shard of a million runs of it plans from a sample; the ids are a range, not a list
        plan = snakesweep.run(huge, out, dry_run=True, shard=(3, 1000000))
        self.assertEqual(plan["runs"], range(3, 1000000000000, 1000000))
        self.assertEqual(plan["estimate_from"], 10000)
        self.assertFalse(os.path.exists(out))
        with self.assertRaisesRegex(ValueError, "more than the 3 allowed"):
            snakesweep.run(CONFIG, out, max_runs=3)

    @staticmethod
    def _toml(d):
        path = os.path.join(d, "py.toml")
        with open(path, "w") as f:
            f.write(TOML)
        return path

    def test_keys_is_the_parameter_table(self):
        text = cli("keys").stdout
        keys = snakesweep.keys()
        self.assertGreater(len(keys), 30)
        for k in keys:
            self.assertIn(k["name"], text)
            self.assertIn(k["description"], text)
        k = next(k for k in keys if k["name"] == "k")
        self.assertEqual((k["units"], k["default"], k["car_field"]), ("N", 2.0, True))


if __name__ == "__main__":
    unittest.main()
