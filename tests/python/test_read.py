"""snakesweep.open reads what `snakesweep run` writes (the same numbers and units as `export
--csv`), files of format 1 as those of today, runs lazily with their labels; classify(record)
gives what `classify` wrote; the label table and the version are the program's."""
import csv
import io
import json
import math
import os
import shutil
import unittest

import numpy as np

import snakesweep
from common import SOURCE, cli, scratch

TOML = ('name = "read"\n\n[fixed]\ncars = 2\nduration = 4\ntransient = 1\n\n[[walls]]\nx = 3\ny = 0\nlength = 1\n'
        'angle = 1.5707963267948966\n\n[vary]\nk = [0.2, 2]\na = [1, 1.5]\n')
FORMAT1 = os.path.join(SOURCE, "tests", "data", "sweep_format1.h5")


def sweep_file():
    d = scratch()
    cfg = os.path.join(d, "read.toml")
    with open(cfg, "w") as f:
        f.write(TOML)
    out = os.path.join(d, "read.h5")
    cli("run", cfg, "-o", out, "-q")
    return out


class Open(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.path = sweep_file()
        cls.sweep = snakesweep.open(cls.path)

    def test_the_summary_is_export_csv_with_its_units(self):
        s = self.sweep.summary
        rows = list(csv.DictReader(io.StringIO(cli("export", self.path, "--csv").stdout)))
        self.assertEqual(len(s), len(rows))
        self.assertEqual(list(s.columns), list(rows[0].keys()))
        for i, row in enumerate(rows):
            for name, text in row.items():
                v = s[name].iloc[i]
                if isinstance(v, str):
                    self.assertEqual(v, text, name)
                elif math.isnan(float(v)):
                    self.assertEqual(text, "nan", name)
                else:
                    self.assertEqual(float(v), float(text), name)
        units = s.attrs["units"]
        self.assertEqual(units["k"], "N")
        self.assertEqual(units["mean_omega"], "rad/s")
        self.assertEqual(units["lyapunov"], "1/s")
        self.assertIn("spring constant", s.attrs["descriptions"]["k"])
        writers = {c["name"]: c["writer"] for c in self.sweep.columns}
        self.assertEqual((writers["mean_omega"], writers["label"]), ("run", "classify"))

    def test_the_records_are_the_summary_without_pandas(self):
        r, s = self.sweep.records, self.sweep.summary.to_records(index=False)
        self.assertEqual(r.dtype, s.dtype)
        for name in r.dtype.names:
            if r.dtype[name].kind == "O":
                self.assertEqual(list(r[name]), list(s[name]), name)
            else:
                np.testing.assert_array_equal(r[name], s[name], err_msg=name)
        self.assertIsInstance(r.label[0], str)
        self.assertEqual(self.sweep.units, self.sweep.summary.attrs["units"])

    def test_the_sweep_knows_its_format_grid_config_and_info(self):
        sw = self.sweep
        self.assertEqual(sw.format_version, 2)
        self.assertEqual(sw.swept, ["k", "a"])
        self.assertEqual(list(sw.grid), ["k", "a"])
        np.testing.assert_array_equal(sw.grid["k"], [0.2, 2])
        self.assertIsNone(sw.adaptive_cells)
        self.assertEqual(sw.config["fixed"]["cars"], 2)
        self.assertEqual(sw.info()["finished"], 4)
        self.assertEqual(sw.info()["format_version"], 2)
        self.assertEqual(len(sw.runs), 4)
        self.assertIn(3, sw.runs)
        self.assertNotIn(99, sw.runs)
        with self.assertRaises(KeyError):
            sw.runs[99]

    def test_a_run_is_its_record_with_its_tables_and_labels(self):
        r = self.sweep.runs[3]
        self.assertEqual(r.omega.shape[1], 4)
        self.assertEqual(r.columns["omega"][0], "car0_left")
        self.assertEqual(r.units["omega"], "rad/s")
        np.testing.assert_array_equal(r.walls, [[3, 0, 1, 1.5707963267948966, 0.3, 1]])  # thickness, height: their defaults
        self.assertEqual(r.columns["walls"][:2], ["x", "y"])
        self.assertEqual(r.cars.shape, (2, len(r.columns["cars"])))
        row = self.sweep.summary.set_index("run_id").loc[3]
        self.assertEqual(r.labels["label"], row["label"])
        self.assertEqual(r.summary["mean_abs_omega"], row["mean_abs_omega"])
        self.assertEqual(r.hash, r.attrs["record_hash"])

    def test_classify_of_a_record_is_what_classify_wrote(self):
        for rid in self.sweep.runs:
            r = self.sweep.runs[rid]
            got = snakesweep.classify(r)
            self.assertEqual(set(got), set(r.labels))
            for k, v in r.labels.items():
                if isinstance(v, float) and math.isnan(v):
                    self.assertTrue(math.isnan(got[k]), k)
                else:
                    self.assertEqual(got[k], v, f"run {rid}: {k}")
        with self.assertRaises(ValueError):
            snakesweep.classify(self.sweep.runs[0], swing_share=0)
        with self.assertRaises(ValueError):
            snakesweep.classify(self.sweep.runs[0], no_such=1)

    def test_to_xarray_puts_a_column_over_the_swept_axes(self):
        ds = self.sweep.to_xarray("mean_abs_omega")
        v = ds["mean_abs_omega"]
        self.assertEqual(v.dims, ("k", "a"))
        self.assertEqual(v.attrs["units"], "rad/s")
        s = self.sweep.summary
        for _, row in s.iterrows():
            self.assertEqual(float(v.sel(k=row["k"], a=row["a"])), row["mean_abs_omega"])
        with self.assertRaises(ValueError):
            self.sweep.to_xarray("no_such_column")


class Ensemble(unittest.TestCase):
    def test_an_ensembles_seed_is_a_dimension_and_its_shares_have_intervals(self):
        d = scratch()
        cfg = os.path.join(d, "ens.toml")
        with open(cfg, "w") as f:
            f.write('name = "ens"\n\n[fixed]\ncars = 1\nduration = 3\ntransient = 1\n\n[vary]\n'
                    'k = [0.2, 2]\nseed = [1, 2, 3]\n')
        out = os.path.join(d, "ens.h5")
        cli("run", cfg, "-o", out, "-q")
        sw = snakesweep.open(out)
        ds = sw.to_xarray("mean_abs_omega")
        self.assertEqual(ds["mean_abs_omega"].dims, ("k", "seed"))
        self.assertEqual(ds["mean_abs_omega"].shape, (2, 3))
        e = sw.ensembles()
        self.assertEqual(len(e), 2)
        self.assertEqual(list(e["members"]), [3, 3])
        share = [c for c in e.columns if c.endswith("_share")]
        self.assertTrue(share)
        for c in share:
            lo, hi = e[c[:-len("_share")] + "_lo"], e[c[:-len("_share")] + "_hi"]
            self.assertTrue(((lo <= e[c]) & (e[c] <= hi)).all(), c)
        self.assertAlmostEqual(float(e[share].sum(axis=1).iloc[0]), 1.0)


class Docs(unittest.TestCase):
    def test_the_walk_through_of_docs_python_md_runs(self):
        with open(os.path.join(SOURCE, "docs", "python.md"), encoding="utf-8") as f:
            page = f.read()
        section = page[page.index("## Read a sweep file"):]
        block = section[section.index("```python") + len("```python"):]
        block = block[:block.index("```")]
        scope = {"PATH": sweep_file()}
        exec(compile(block, "docs/python.md", "exec"), scope)  # noqa: S102 (the page's own example)
        self.assertEqual(scope["sweep"].format_version, 2)
        self.assertTrue(scope["snakesweep"].classify(scope["r"])["label"] == scope["r"].labels["label"])


class Format1(unittest.TestCase):
    def test_a_file_of_format_1_opens_as_todays(self):
        d = scratch()
        path = os.path.join(d, "old.h5")
        shutil.copy(FORMAT1, path)
        sw = snakesweep.open(path)
        self.assertEqual(sw.format_version, 1)
        self.assertEqual(sw.swept, ["a", "k"])
        np.testing.assert_array_equal(sw.grid["a"], [0.75, 1.0, 1.5])
        np.testing.assert_array_equal(sw.adaptive_cells, [[0, 2, 0, 2]])
        self.assertEqual(sw.cell_axes, ["a", "k"])
        r = sw.runs[0]
        np.testing.assert_array_equal(r.walls, [[2, 0, 1, 1.5707963, 0.05, 0.2]])
        np.testing.assert_array_equal(r.boxes, [[-1, 0.5, 0, 0.1, 0.1, 0.1, 0.2]])
        mass = r.columns["cars"].index("body_mass")
        np.testing.assert_array_equal(r.cars[:, mass], [0.3, 0.35])
        self.assertEqual(r.labels["label"], "stationary")
        self.assertEqual(len(sw.summary), 4)

    def test_a_file_that_is_not_one_is_an_oserror_naming_it(self):
        d = scratch()
        bad = os.path.join(d, "bad.h5")
        with open(bad, "w") as f:
            f.write("text")
        with self.assertRaises(OSError) as e:
            snakesweep.open(bad)
        self.assertIn("bad.h5", str(e.exception))
        with self.assertRaises(FileNotFoundError):
            snakesweep.open(os.path.join(d, "none.h5"))


class Tables(unittest.TestCase):
    def test_the_label_table_and_the_version_are_the_programs(self):
        self.assertEqual(snakesweep.labels(), json.loads(cli("keys", "--labels", "--json").stdout))
        self.assertEqual([lab["name"] for lab in snakesweep.labels()][:4],
                         ["stationary", "oscillating", "straight", "meandering"])
        self.assertEqual(cli("--version").stdout.strip(), snakesweep.__version__)

    def test_series_takes_the_command_lines_controls(self):
        t = np.arange(4000) * 0.01
        x = np.sin(2 * np.pi * t)
        self.assertEqual(snakesweep.series(x, 0.01)["label"], "periodic")
        self.assertEqual(snakesweep.series(x, 0.01)["n"], len(x))
        self.assertEqual(snakesweep.series(x, 0.01, from_=10)["n"], len(x) - 1000)  # t = i dt >= 10
        c = snakesweep.series(x, 0.01, curve=True)["curve"]
        self.assertEqual(sorted(c), ["in_fit", "kantz", "rosenstein", "step", "time"])
        self.assertEqual(len(c["time"]), len(c["rosenstein"]))
        two = snakesweep.series(np.c_[x, np.cos(2 * np.pi * t)], 0.01)
        one = snakesweep.series(x, 0.01)
        for key in ("series", "columns", "label", "n", "dt", "lyapunov", "k01", "line_share", "embedding", "stationarity"):
            self.assertIn(key, one)
            self.assertIn(key, two)
        self.assertEqual(two["columns"], ["x0", "x1"])
        self.assertEqual(one["columns"], ["x"])
        for bad in ({"line_share": 0}, {"line_share": 1.5}, {"surrogate_margin": -1}, {"fixedpoint_tail": 2}):
            with self.assertRaises(ValueError):
                snakesweep.series(x, 0.01, **bad)


if __name__ == "__main__":
    unittest.main()
