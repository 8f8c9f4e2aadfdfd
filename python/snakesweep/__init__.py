"""snakesweep from Python: the engine, the sweeps and the classifier of the C++ program, in a
notebook (docs/python.md, "Run from Python").

    import snakesweep
    r = snakesweep.simulate(cars=5, k=2, a=1, duration=60)     # one run: r.t, r.omega, r.attrs, r.hash
    sim = snakesweep.Simulation(cars=5, k=2)                    # a running one: advance, save_state, set_drive
    snakesweep.series(x, dt=0.01)                               # is my series chaotic? (as `series --json`)
    snakesweep.run("sweeps/examples/demo.toml", "demo.h5")      # a sweep (as `snakesweep run`)
    snakesweep.keys()                                           # every parameter: units, default, range

Every parameter is a keyword with the config's name, units and range (`snakesweep keys`):
per-car lists as car_<field>=[...], walls, boxes and ramps as lists of dicts of their fields,
preset="reference". Bad input raises ValueError with the config reader's message; Ctrl-C
stops a long call (KeyboardInterrupt; a sweep keeps its finished runs). Long calls release
the GIL: simulations in several Python threads run at once.
"""
import json as _json
import operator as _operator
import os as _os
import warnings as _warnings

from . import _snakesweep
from ._toml import config_text as _config_text
from ._toml import simulation_text as _simulation_text

__all__ = ["simulate", "Simulation", "SimulationState", "Record", "series", "run", "keys", "open", "Sweep",
           "classify", "labels", "__version__"]

__version__ = _snakesweep.__version__  # the program's (snakesweep --version, the files' program_version)

SimulationState = _snakesweep.SimulationState


def keys():
    """The parameter table: one dict per parameter (name, units, default, default_text, kind,
    low, high, low_open, description, car_field, label), as `snakesweep keys` prints it
    (default_text: the default as the front ends apply it, "2/3 of duration" for transient;
    label: a figure's axis name, "rod constant k")."""
    return _snakesweep._keys()


def _with_simulate_defaults(params):
    """The defaults of `snakesweep simulate`: the transient is 2/3 of the duration unless
    given, and the run goes to its duration unless early_stop = True (a sweep's default)."""
    params = dict(params)
    params.setdefault("early_stop", False)
    if "transient" not in params:
        duration = params.get("duration", next(k["default"] for k in keys() if k["name"] == "duration"))
        try:
            params["transient"] = _snakesweep._default_transient(float(duration))
        except (TypeError, ValueError):
            pass  # the reader names the bad duration
    return params


def _spec_text(params):
    try:
        return _simulation_text(_with_simulate_defaults(params))
    except TypeError as e:
        raise ValueError(str(e)) from None


class Record:
    """One run's record, as `snakesweep simulate` writes it to /runs/000000 of its file.

    arrays: every recorded dataset as a numpy array (t, omega, phi, x, joint_yaw, pose, ...):
            the file's names, shapes and types (float32 where the file stores float32);
            each is also an attribute (record.omega).
    units, descriptions, columns: per array its units, what it holds and its column names.
    attrs:  the run's attributes (every parameter, status, record_hash, ...).
    summary: the run's row of /summary (parameters, status, mean_omega, mean_speed, ...).
    hash:   the record hash the file stores (attrs["record_hash"]).
    labels: the label columns `classify` wrote for the run (a run of snakesweep.open's sweep;
            {} elsewhere: snakesweep.classify(record) labels any record).
    """

    def __init__(self, d):
        self.labels = {}
        self.arrays = d["arrays"]
        self.units = d["units"]
        self.descriptions = d["descriptions"]
        self.columns = d["columns"]
        self.attrs = d["attrs"]
        self.summary = d.get("summary", {})

    @property
    def hash(self):
        return self.attrs.get("record_hash", "")

    @property
    def status(self):
        return self.attrs.get("status", "")

    def __getattr__(self, name):
        arrays = self.__dict__.get("arrays", {})
        if name in arrays:
            return arrays[name]
        raise AttributeError(f"Record has no array or attribute '{name}' (arrays: {', '.join(arrays)})")

    def __dir__(self):
        return list(super().__dir__()) + list(self.arrays)

    def __repr__(self):
        t = self.arrays.get("t")
        span = f", t = {t[0]:g}..{t[-1]:g} s" if t is not None and len(t) else ""
        return f"<Record {self.status}{span}, {len(self.arrays)} arrays, hash {self.hash}>"


def simulate(**params):
    """One simulation, as `snakesweep simulate` runs it: the same defaults (the transient 2/3
    of the duration), the same checks, the same record (bit for bit: Record.hash equals the
    file's record_hash). Returns a Record.

{keys}"""
    return Record(_snakesweep._simulate(_spec_text(params)))


class Simulation:
    """A running simulation for interactive experiments: quench k, kick a wheel, go on.

    step(n), advance(seconds), time, steps, dt, status, message; save_state() and
    restore_state(state) (exact: the continuation is bit for bit the saved one's);
    set_drive(k=, a=) (every wheel's rod constant k [N] and the neuron gain a),
    set_slope(grade), perturb_wheel(wheel, dx=0, dphi=0); observe(): the current phi, omega,
    x and torque of every wheel and the centre of mass as numpy arrays; clone().

{keys}"""

    def __init__(self, **params):
        self._sim = _snakesweep._Simulation(_spec_text(params))

    def step(self, n=1):
        """n physics steps, a whole number with n x dt <= 1e7 s (Ctrl-C stops at a step
        boundary: KeyboardInterrupt)."""
        if isinstance(n, bool):
            raise TypeError("step(n): n is a number of steps, not a bool")
        self._sim.step(_operator.index(n))  # 1.5 is refused, not rounded

    def advance(self, seconds):
        """Steps for `seconds` of simulated time (rounded to whole steps)."""
        self._sim.advance(float(seconds))

    time = property(lambda self: self._sim.time, doc="simulated time [s]")
    steps = property(lambda self: self._sim.steps, doc="steps done")
    dt = property(lambda self: self._sim.dt, doc="the step [s]")
    status = property(lambda self: self._sim.status, doc="ok, diverged or error")
    message = property(lambda self: self._sim.message, doc="why it diverged or failed")
    wheels = property(lambda self: self._sim.wheels, doc="number of wheels (2 per car)")
    k = property(lambda self: self._sim.k, doc="the drive's rod constant k now [N]")
    a = property(lambda self: self._sim.a, doc="the neuron gain a now")

    def save_state(self):
        """Everything the next step depends on (a SimulationState)."""
        return self._sim.save_state()

    def restore_state(self, state):
        """Puts a saved state back (a state of a simulation of the same spec)."""
        self._sim.restore_state(state)

    def set_drive(self, k=None, a=None):
        """Every wheel's rod constant k [N] and the neuron gain a from now on (None: unchanged)."""
        self._sim.set_drive(self.k if k is None else float(k), self.a if a is None else float(a))

    def set_slope(self, grade):
        """The ground's grade g = tan(angle), uphill along +x, from now on."""
        self._sim.set_slope(float(grade))

    def perturb_wheel(self, wheel, dx=0.0, dphi=0.0):
        """Shifts wheel `wheel`'s membrane potential by dx and its measured angle by dphi [rad]."""
        self._sim.perturb_wheel(int(wheel), float(dx), float(dphi))

    def observe(self):
        """Now: t [s]; phi [rad], omega [rad/s], x, torque [N m] of every wheel (car0_left,
        car0_right, car1_left, ...); com [m] and com_velocity [m/s] of the train."""
        return self._sim.observe()

    def clone(self):
        """An exact copy (its continuation is bit for bit this one's)."""
        c = Simulation.__new__(Simulation)
        c._sim = self._sim.clone()
        return c

    def __repr__(self):
        return f"<Simulation t = {self.time:g} s, {self.status}, k = {self.k:g} N, a = {self.a:g}>"


_SERIES_OPTIONS = {  # the CLI's controls: name -> (low, high, low open), as `snakesweep series` checks them
    "fixedpoint_tail": (0.0, 1.0, False), "line_share": (0.0, 1.0, True), "surrogate_margin": (0.0, 1.0, True),
}


def series(x, dt, columns=None, *, from_=None, fixedpoint_tail=0.001, line_share=0.9, surrogate_margin=0.8, curve=False):
    """Classifies a time series sampled every dt, exactly as `snakesweep series FILE --json`
    does on the same numbers: a dict with the same keys and values (label, lyapunov,
    lyapunov_note, k01, frequencies, noise, surrogates, ...). x: a 1-D array (one series) or
    a 2-D array (samples x observables: the multivariate path). columns: the name (1-D) or
    names (2-D) shown in the result (default "x", or "x0", "x1", ...). The CLI's controls:
    from_ (--from: leave out the samples before this time, t = i dt), fixedpoint_tail,
    line_share, surrogate_margin (--fixedpoint-tail, --line-share, --surrogate-margin; their
    defaults and ranges); curve=True (--curve, one column): result["curve"] holds the divergence
    curves as numpy arrays (step, time, rosenstein, in_fit, kantz: what --curve writes as CSV).
    One shape for one column or several: the keys series, columns, label, reason, n, dt, the
    exponent's (lyapunov, lyapunov_uncertainty, lyapunov_note, ...), k01, line_share,
    independent_frequencies, lines_overruled, embedding, surrogates, stationarity and
    time_asymmetry are always there; one column adds its spectrum (frequencies, ...), noise and
    weak_determinism."""
    import numpy as np

    for name, value in (("fixedpoint_tail", fixedpoint_tail), ("line_share", line_share),
                        ("surrogate_margin", surrogate_margin)):
        lo, hi, lo_open = _SERIES_OPTIONS[name]
        if not isinstance(value, (int, float)) or not ((value > lo) if lo_open else (value >= lo)) or not value <= hi:
            raise ValueError(f"series: {name} must be {'>' if lo_open else '>='} {lo:g} and <= {hi:g}, got {value!r}")

    raw = np.asarray(x)
    # real numbers only: a complex array lost its imaginary part, strings were parsed
    if raw.dtype.kind not in "iuf":
        raise ValueError(f"series: expected an array of real numbers, got dtype {raw.dtype}"
                         + (" (complex: give the real part, the modulus or both as columns)" if raw.dtype.kind == "c" else ""))
    a = np.ascontiguousarray(raw, dtype=float)
    if a.ndim == 1:
        names = [columns if isinstance(columns, str) else (columns[0] if columns else "x")]
        if columns is not None and not isinstance(columns, str) and len(columns) != 1:
            raise ValueError(f"series: a 1-D array has one column, got {len(columns)} names")
    elif a.ndim == 2:
        names = [columns] if isinstance(columns, str) else list(columns) if columns is not None else [f"x{i}" for i in range(a.shape[1])]
        if len(names) != a.shape[1]:
            raise ValueError(f"series: {a.shape[1]} columns, but {len(names)} names")
    else:
        raise ValueError(f"series: expected a 1-D or 2-D array, got {a.ndim}-D")
    if not all(isinstance(n, str) for n in names):
        raise ValueError("series: column names must be strings")
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise ValueError(f"series: column names must differ, {twice[0]!r} is given twice")
    if from_ is not None:
        if not isinstance(from_, (int, float)) or from_ != from_:
            raise ValueError(f"series: from_ must be a time in the units of dt, got {from_!r}")
        first = max(0, int(np.ceil(float(from_) / float(dt) - 1e-9))) if float(dt) > 0 else 0
        a = np.ascontiguousarray(a[first:])
    if curve and a.ndim == 2 and a.shape[1] > 1:
        raise ValueError("series: curve=True is for one column (as the command line's --curve)")
    text, curves = _snakesweep._series(a, float(dt), names, float(fixedpoint_tail), float(line_share),
                                       float(surrogate_margin), bool(curve))
    result = _json.loads(text)
    if curve:
        lines = [line for line in curves.splitlines() if line and not line.startswith("#")]
        header = lines[0].split(",")
        values = [[float(v) if v else float("nan") for v in line.split(",")] for line in lines[1:]]
        table = np.array(values, dtype=float).reshape(len(values), len(header))
        result["curve"] = {name: table[:, i] for i, name in enumerate(header)}
        result["curve"]["in_fit"] = result["curve"]["in_fit"].astype(bool)
    return result


def run(config, output, threads=None, resume=False, force=False, preset=None, progress=None, classify=True,
        shard=None, dry_run=False, max_runs=1_000_000):
    """A sweep, as `snakesweep run CONFIG -o OUTPUT` makes it: the same file, resumable
    (resume=True completes a stopped one), labelled unless classify=False. config: a path to
    a TOML config or a dict of the same tables ({"fixed": {...}, "vary": {"k": [1, 2]}, ...}).
    progress(done, total, failed) is called after every run (failed: the failed runs so far, as the
    command line counts them). shard=(I, N): only the runs with
    id % N == I (snakesweep merge joins the shards' files). dry_run=True runs nothing and
    returns the plan: runs (their ids, a range), simulated_seconds, core_seconds (estimated
    from estimate_from of the runs: all of them up to 100,000, an even sample beyond), threads.
    A sweep (a shard) of more than max_runs runs is refused from the axes' sizes before anything
    is expanded (ValueError, with the count and a cost estimate); max_runs is at most
    10,000,000, what one file holds (a larger grid runs in shards). Ctrl-C stops
    the sweep cleanly (KeyboardInterrupt; the finished runs stay in the file). Returns a dict:
    output, planned, done, skipped, failed, wall_seconds, labelled, warnings."""
    if isinstance(config, (str, _os.PathLike)):
        text, path = "", _os.fspath(config)
    else:
        try:
            text, path = _config_text(config), ""
        except TypeError as e:
            raise ValueError(str(e)) from None
    index, count = shard if shard is not None else (0, 1)
    return _snakesweep._run(text, path, _os.fspath(output), int(threads or 0), bool(resume), bool(force),
                            preset or "", progress, bool(classify), lambda w: _warnings.warn(w, stacklevel=3),
                            int(index), int(count), bool(dry_run), int(max_runs))


from ._sweep import Runs, Sweep, classify, labels, open  # noqa: E402 (they use Record above)

def _keys_doc():
    """Every keyword: its units, default, range and meaning, from the parameter table."""
    lines = ["Keywords (every key of the parameter table; `snakesweep keys`):", ""]
    for k in keys():
        units = f" [{k['units']}]" if k["units"] else ""
        if k["kind"] == "flag":
            default, allowed = ("True" if k["default"] else "False"), "True or False"
        else:
            default = f"{k['default']:g}"
            allowed = f"{'>' if k['low_open'] else '>='} {k['low']:g}, <= {k['high']:g}" + \
                (" (whole)" if k["kind"] == "integer" else "")
        lines.append(f"    {k['name']}{units} = {default}: {k['description']} ({allowed})")
        if k["car_field"]:
            lines.append(f"    car_{k['name']}{units}: the same per car, a list head first")
    lines += ["    walls, boxes, ramps: lists of dicts of their fields (`snakesweep keys`)",
              "    preset: " + _snakesweep._presets() + " (set before every other key)"]
    return "\n".join(lines)


simulate.__doc__ = simulate.__doc__.replace("{keys}", _keys_doc())
Simulation.__doc__ = Simulation.__doc__.replace("{keys}", _keys_doc())


def _stubs():
    """The package's type stubs (__init__.pyi), written at build time from the parameter table."""
    params = []
    for k in keys():
        t = "bool" if k["kind"] == "flag" else "int" if k["kind"] == "integer" else "float"
        params.append(f"{k['name']}: {t} = ...")
        if k["car_field"]:
            params.append(f"car_{k['name']}: Sequence[float] = ...")
    params += ["walls: Sequence[Mapping[str, float]] = ...", "boxes: Sequence[Mapping[str, float]] = ...",
               "ramps: Sequence[Mapping[str, float]] = ...", "preset: str = ..."]
    kw = ", ".join(params)
    return f'''# Written by the build from the parameter table (python/snakesweep/__init__.py, _stubs).
from typing import Any, Callable, Mapping, Optional, Sequence, Union
import os
import numpy as np

class SimulationState:
    steps: int

class Record:
    arrays: dict[str, np.ndarray]
    units: dict[str, str]
    descriptions: dict[str, str]
    columns: dict[str, list[str]]
    attrs: dict[str, Union[float, int, str]]
    summary: dict[str, Union[float, int, str]]
    hash: str
    status: str
    labels: dict[str, Union[float, int, str]]
    def __getattr__(self, name: str) -> np.ndarray: ...

__version__: str

def keys() -> list[dict[str, Any]]: ...
def simulate(*, {kw}) -> Record: ...

class Simulation:
    def __init__(self, *, {kw}) -> None: ...
    time: float
    steps: int
    dt: float
    status: str
    message: str
    wheels: int
    k: float
    a: float
    def step(self, n: int = 1) -> None: ...
    def advance(self, seconds: float) -> None: ...
    def save_state(self) -> SimulationState: ...
    def restore_state(self, state: SimulationState) -> None: ...
    def set_drive(self, k: Optional[float] = None, a: Optional[float] = None) -> None: ...
    def set_slope(self, grade: float) -> None: ...
    def perturb_wheel(self, wheel: int, dx: float = 0.0, dphi: float = 0.0) -> None: ...
    def observe(self) -> dict[str, Any]: ...
    def clone(self) -> "Simulation": ...

def series(x: np.ndarray, dt: float, columns: Union[None, str, Sequence[str]] = None, *, from_: Optional[float] = None,
           fixedpoint_tail: float = 0.001, line_share: float = 0.9, surrogate_margin: float = 0.8,
           curve: bool = False) -> dict[str, Any]: ...
def run(config: Union[str, os.PathLike, Mapping[str, Any]], output: Union[str, os.PathLike], threads: Optional[int] = None,
        resume: bool = False, force: bool = False, preset: Optional[str] = None,
        progress: Optional[Callable[[int, int, int], None]] = None, classify: bool = True,
        shard: Optional[tuple[int, int]] = None, dry_run: bool = False, max_runs: int = 1_000_000) -> dict[str, Any]: ...

class Runs:
    def __len__(self) -> int: ...
    def __iter__(self) -> Any: ...
    def __contains__(self, run_id: int) -> bool: ...
    def __getitem__(self, run_id: int) -> Record: ...
    def keys(self) -> list[int]: ...

class Sweep:
    path: str
    attrs: dict[str, Union[float, int, str]]
    columns: list[dict[str, str]]
    format_version: int
    grid: dict[str, np.ndarray]
    adaptive_cells: Optional[np.ndarray]
    cell_axes: list[str]
    labelled: bool
    runs: Runs
    config: dict[str, Any]
    config_text: str
    swept: list[str]
    summary: Any  # pandas.DataFrame
    records: np.recarray
    units: dict[str, str]
    def info(self) -> dict[str, Any]: ...
    def ensembles(self) -> Any: ...  # pandas.DataFrame
    def to_xarray(self, value: Union[None, str, Sequence[str]] = None) -> Any: ...  # xarray.Dataset

def open(path: Union[str, os.PathLike]) -> Sweep: ...
def classify(record: Record, multivariate: bool = False, *, still_omega: float = ..., oscillating_ratio: float = ...,
             sync_ratio: float = ..., swing_share: float = ...) -> dict[str, Any]: ...
def labels() -> list[dict[str, str]]: ...
'''
