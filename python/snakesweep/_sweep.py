"""Reading a sweep file (docs/python.md, "Read a sweep file"): snakesweep.open(path).

Everything is read by the program's own reader (the C++ module): the file is probed and checked
against the schema before it is used, every dataset's shape against its run before it is read,
and files of either format (1 and 2) give the same objects. No attribute text is parsed here.
"""
import json as _json
import os as _os

from . import _snakesweep


def labels():
    """The label table, in physical order: one dict per label (name, colour, hatch, meaning),
    as `snakesweep keys --labels --json` prints it; what the report and the figure scripts draw."""
    return _json.loads(_snakesweep._labels())


def _label_columns():
    """The label columns that `classify` writes, in their order (the file's schema)."""
    return list(_snakesweep._label_columns())


_THRESHOLDS = {  # name: (low, high, low open), as `snakesweep classify` checks them
    "still_omega": (0.0, 1e6, False), "oscillating_ratio": (0.0, 1.0, False),
    "sync_ratio": (0.0, 10.0, False), "swing_share": (0.0, 1.0, True),
}


def classify(record, multivariate=False, **thresholds):
    """Labels one run as `snakesweep classify` labels a sweep file's runs: a dict with the keys
    of the label columns it writes (label, lyapunov, k01, dominant_freq, spectral_entropy,
    lr_sync, swing_freq, swing_phase, model_lyapunov, model_cross, chaos_evidence, mv_label,
    mv_lyapunov, mv_coordinates; NaN and "" where not computed) and, for data that are not
    numbers, "unusable" (why the label is error). record: a Record (snakesweep.simulate, or a run
    of snakesweep.open); its t, omega and joint_yaw arrays and its attributes (status, the
    statistics window, the model tests' verdict) are used. thresholds: still_omega,
    oscillating_ratio, sync_ratio, swing_share (classify's options)."""
    import numpy as np

    th = _snakesweep._RobotThresholds()
    for name, value in thresholds.items():
        if name not in _THRESHOLDS:
            raise ValueError(f"classify: no threshold '{name}'; expected one of {', '.join(_THRESHOLDS)}")
        lo, hi, lo_open = _THRESHOLDS[name]
        v = float(value)
        if not (v > lo if lo_open else v >= lo) or not v <= hi:
            raise ValueError(f"classify: {name} must be {'>' if lo_open else '>='} {lo:g} and <= {hi:g}, got {value!r}")
        setattr(th, name, v)
    arrays = record.arrays
    for need in ("t", "omega"):
        if need not in arrays:
            raise ValueError(f"classify: the record has no '{need}' array (a sweep's record key keeps it)")
    yaw = arrays.get("joint_yaw")
    if yaw is None:
        yaw = np.zeros((0, 0))
    omega = arrays["omega"]
    if omega.ndim == 1:
        omega = omega.reshape(-1, 1)
    return dict(_snakesweep._classify(arrays["t"], omega, yaw, dict(record.attrs), th, bool(multivariate)))


class Runs:
    """The runs of a sweep file by run id (sweep.runs[42]): each read when asked for, as a
    Record with .labels (its label columns, where the file is labelled). len(), iteration over
    the run ids (of /summary, in its order), `id in runs`."""

    def __init__(self, sweep):
        self._sweep = sweep

    def __len__(self):
        return len(self._sweep._ids)

    def __iter__(self):
        return iter(self._sweep._ids)

    def __contains__(self, run_id):
        return run_id in self._sweep._row

    def keys(self):
        return list(self._sweep._ids)

    def __getitem__(self, run_id):
        from . import Record

        try:
            rid = int(run_id)
        except (TypeError, ValueError):
            raise KeyError(run_id) from None
        if rid != run_id or rid not in self._sweep._row:
            raise KeyError(f"no run {run_id!r} in {self._sweep.path} (its runs: {_ids_text(self._sweep._ids)})")
        d = _snakesweep._read_run(self._sweep.path, rid)
        s = self._sweep
        row = s._row[rid]
        d["summary"] = {c["name"]: _cell(s._data[c["name"]][row]) for c in s.columns}
        r = Record(d)
        r.labels = {k: d["summary"][k] for k in _label_columns() if k in d["summary"]} if s.labelled else {}
        return r


def _ids_text(ids):
    ids = list(ids)
    return ", ".join(str(i) for i in ids[:8]) + (f", ... ({len(ids)} runs)" if len(ids) > 8 else "") if ids else "none"


def _cell(v):
    """A summary cell as plain Python (a numpy scalar as float or int)."""
    if hasattr(v, "item"):
        return v.item()
    return v


class Sweep:
    """A sweep file, opened by snakesweep.open(path).

    summary         /summary as a pandas DataFrame, one row per finished run; .attrs["units"] and
                    .attrs["descriptions"]: column -> text (the schema's)
    records         /summary as a numpy record array (no pandas); units: column -> text
    columns         the summary's columns: dicts of name, type (f64, i64, str), units,
                    description and writer (run, classify)
    config          the config the sweep ran (a dict of its TOML tables; {} for a simulate file);
                    config_text: its text
    attrs           the root attributes (program_version, config_hash, run_count, ...)
    format_version  the file's format (1 or 2: docs/output.md)
    grid            every swept parameter's values in grid order (dict, numpy arrays)
    adaptive_cells  an adaptive sweep's kept cells (n x 4 index ranges i0, i1, j0, j1 over the
                    grids of cell_axes), else None; cell_axes: their two axes
    runs            the runs by run id, each read when asked for (Runs)
    info()          what `snakesweep info --json` says (a dict)
    to_xarray(value)  a column over the swept axes (an xarray Dataset; seed a dimension)
    ensembles()     the label shares per cell of an ensemble with their intervals (DataFrame)
    """

    def __init__(self, path):
        self.path = _os.fspath(path)
        d = _snakesweep._open(self.path)
        self.attrs = d["root"]
        self._swept = d["swept"]
        self.columns = d["columns"]
        self._data = d["data"]
        self.format_version = int(self.attrs.get("format_version", 1))
        self.grid = {name: values for name, values in d["grid"]["axes"]}
        cells = d["grid"]["cells"]
        self.cell_axes = list(d["grid"]["cell_axes"])
        self.adaptive_cells = cells if self.cell_axes else None
        self._ids = [int(i) for i in self._data["run_id"]]
        self._row = {rid: i for i, rid in enumerate(self._ids)}
        self.labelled = any(c["name"] == "label" for c in self.columns)
        self.runs = Runs(self)
        self._summary = None

    @property
    def config_text(self):
        return self.attrs.get("config", "")

    @property
    def config(self):
        """The config as a dict of its tables (parsed with tomllib; {} where the file holds a
        command line, as `simulate` files do)."""
        import tomllib

        try:
            return tomllib.loads(self.config_text)
        except tomllib.TOMLDecodeError:
            return {}

    @property
    def swept(self):
        """The swept parameters in the config's order."""
        return list(self._swept)

    @property
    def records(self):
        """/summary as a numpy record array (text columns as Python str objects): the table
        without pandas, for scripts that only index it (pandas' import alone takes 0.25 s)."""
        import numpy as np

        arrays = [np.asarray(self._data[c["name"]], dtype=object if c["type"] == "str" else None)
                  for c in self.columns]
        return np.rec.fromarrays(arrays, names=[c["name"] for c in self.columns])

    @property
    def units(self):
        """The summary's units: column -> text (the schema's)."""
        return {c["name"]: c["units"] for c in self.columns}

    @property
    def summary(self):
        if self._summary is None:
            import pandas as pd

            df = pd.DataFrame({c["name"]: self._data[c["name"]] for c in self.columns})
            df.attrs["units"] = self.units
            df.attrs["descriptions"] = {c["name"]: c["description"] for c in self.columns}
            df.attrs["path"] = self.path
            self._summary = df
        return self._summary

    def info(self):
        return _json.loads(_snakesweep._info(self.path))

    def ensembles(self):
        """One row per cell of the other swept parameters of an ensemble (seed swept): the cell's
        values, members, per label its share with a 95 % Wilson interval (columns <label>_share,
        <label>_lo, <label>_hi) and per result column its mean and standard error
        (<column>_mean, <column>_error), as `snakesweep info` computes them. An empty
        DataFrame for a sweep without seeds."""
        import pandas as pd

        rows = []
        for e in self.info().get("ensembles", []) or []:
            r = dict(e.get("cell", {}))
            r["members"] = e.get("members")
            for name, sh in (e.get("shares") or {}).items():
                r[f"{name}_share"] = sh.get("share")
                r[f"{name}_lo"] = sh.get("low")
                r[f"{name}_hi"] = sh.get("high")
            for name, m in (e.get("results") or {}).items():
                r[f"{name}_mean"] = m.get("mean")
                r[f"{name}_error"] = m.get("error")
            rows.append(r)
        return pd.DataFrame(rows)

    def to_xarray(self, value=None):
        """The summary over the swept axes as an xarray Dataset: one dimension per swept
        parameter (in grid order; seed too for an ensemble), a variable per column asked for
        (value: a column name or a list of them; default every number column that is not a
        swept parameter), NaN (or "") where the grid has no finished run. Units and
        descriptions as the variables' attrs."""
        import numpy as np
        import xarray as xr

        df = self.summary
        dims = [n for n in self.swept if n in df.columns]
        if not dims:
            raise ValueError(f"to_xarray: {self.path} has no swept parameters (a simulate file)")
        if value is None:
            names = [c["name"] for c in self.columns if c["type"] != "str" and c["name"] not in dims and c["name"] != "run_id"]
        else:
            names = [value] if isinstance(value, str) else list(value)
        for n in names:
            if n not in df.columns:
                raise ValueError(f"to_xarray: {self.path} has no column '{n}' "
                                 f"(its columns: {', '.join(df.columns)})")
        coords = {}
        for n in dims:
            grid = self.grid.get(n)
            coords[n] = np.asarray(grid) if grid is not None else np.unique(df[n].to_numpy())
        shape = tuple(len(coords[n]) for n in dims)
        index = []
        for n in dims:
            pos = {float(v): i for i, v in enumerate(coords[n])}
            index.append(np.array([pos.get(float(v), -1) for v in df[n].to_numpy()]))
        ok = np.all([i >= 0 for i in index], axis=0) if index else np.zeros(0, bool)
        variables = {}
        for n in names:
            col = df[n].to_numpy()
            text = col.dtype == object
            grid = np.full(shape, "" if text else np.nan, dtype=object if text else float)
            grid[tuple(i[ok] for i in index)] = col[ok]
            variables[n] = (dims, grid, {"units": df.attrs["units"].get(n, ""),
                                         "description": df.attrs["descriptions"].get(n, "")})
        units = df.attrs["units"]
        ds = xr.Dataset(variables, coords={n: (n, coords[n], {"units": units.get(n, "")}) for n in dims})
        ds.attrs["path"] = self.path
        ds.attrs["config_hash"] = self.attrs.get("config_hash", "")
        return ds

    def __repr__(self):
        return (f"<Sweep {self.path}: format {self.format_version}, {len(self._ids)} runs"
                f"{', labelled' if self.labelled else ''}, swept {', '.join(self.swept) or 'nothing'}>")


def open(path):  # noqa: A001 (the package's open, as h5py.File or xarray.open_dataset)
    """Opens a sweep file (of `snakesweep run`, `simulate` or `merge`; format 1 or 2) for
    reading: a Sweep. Raises OSError, naming the file and the object, for a file that is not
    one or is damaged."""
    p = _os.fspath(path)
    if not _os.path.exists(p):
        raise FileNotFoundError(f"{p}: no such file")
    return Sweep(p)

