// The Python module `snakesweep._snakesweep` (docs/python.md, "Run from Python"): a thin layer
// over the libraries, one file per part, like the command line's. The package around it
// (python/snakesweep/__init__.py) turns keyword arguments into the config's TOML, so that a
// spec from Python is read, checked and defaulted by the very code that reads a config.
//
//   bind_simulate.cpp    _simulate(text): one run, its record as numpy arrays and attributes
//   bind_simulation.cpp  Simulation: step, advance, save/restore, drive, slope, kicks
//   bind_series.cpp      _series(x, dt, names): the classifier on arrays, as `series --json`
//   bind_sweep.cpp       _run(...): a sweep as `snakesweep run`; _keys(): the parameter table
//   bind_read.cpp        _open, _read_run, _classify, _labels: a sweep file read as every command reads it
//
// Every long call releases the GIL and can be stopped by Ctrl-C (KeyboardInterrupt): the
// sweep's own interrupt handling (sweeps/run/interrupt.hpp), installed while the call runs.
//
// Errors: a bad spec or config raises ValueError with the config reader's message; a file
// that cannot be written or read raises OSError; an interrupt raises KeyboardInterrupt.
#pragma once

#include "output/run_data.hpp"
#include "sweeps/config/config.hpp"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace snake::py {

namespace pyb = pybind11;

/// The one-run config that `text` (a config's TOML made by the package) describes: its spec.
/// Throws ValueError with the reader's message, without the file and line it gives (the
/// text has no lines the caller wrote).
SimSpec spec_of(const std::string& text);

/// While alive, SIGINT and SIGTERM set the sweep's interrupt flag instead of Python's (one
/// guard for every thread that holds one: the first installs it, the last restores Python's).
class Interrupts {
public:
    Interrupts();
    ~Interrupts();
    Interrupts(const Interrupts&) = delete;
    Interrupts& operator=(const Interrupts&) = delete;
    /// True once Ctrl-C (or SIGTERM) arrived while a guard was alive.
    static bool requested();
};

/// An attribute as Python's float, int or str.
pyb::object attr_value(const out::AttrValue& v);
/// A run's record as the package's Record reads it: {"arrays", "units", "descriptions",
/// "columns", "attrs"} (numpy arrays: float32 where the array is stored as float32).
pyb::dict record_dict(const out::RunData& run);

void bind_simulate(pyb::module_& m);
void bind_read(pyb::module_& m);
void bind_simulation(pyb::module_& m);
void bind_series(pyb::module_& m);
void bind_sweep(pyb::module_& m);

}  // namespace snake::py
