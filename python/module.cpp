// The module's entry (python/bindings.hpp): the exceptions the libraries throw as Python's,
// the interrupt guard, and the parts.
#include "python/bindings.hpp"

#include "engine/simulation.hpp"
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/run/interrupt.hpp"

#include <mutex>
#include <regex>

namespace snake::py {

SimSpec spec_of(const std::string& text) {
    try {
        const SweepConfig c = parse_config(text, "snakesweep");
        if (c.run_count() != 1) throw ConfigError("a simulation has one value per key, not a sweep");
        return c.run_spec(0);
    } catch (const ConfigError& e) {  // a keyword is a key of [fixed]: 'fixed.k' is the caller's 'k'
        static const std::regex fixed(R"(key 'fixed\.)");
        throw ConfigError(std::regex_replace(e.what(), fixed, "key '"));
    }
}

namespace {
std::mutex g_mutex;
int g_count = 0;
std::unique_ptr<InterruptGuard> g_guard;
bool g_requested = false;
}  // namespace

Interrupts::Interrupts() {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (g_count++ == 0) {
        g_requested = false;
        g_guard = std::make_unique<InterruptGuard>();
    }
}

Interrupts::~Interrupts() {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (--g_count == 0) {
        g_requested = g_requested || interrupt_signal() != 0;
        g_guard.reset();
    }
}

bool Interrupts::requested() { return g_requested || interrupt_signal() != 0; }

namespace {

/// "snakesweep:3: key 'k': must be >= 0" -> "key 'k': must be >= 0": the text was made by
/// the package, its lines are not the caller's.
std::string without_place(const std::string& what) {
    static const std::regex place(R"(^snakesweep:\d+: )");
    return std::regex_replace(what, place, "");
}

}  // namespace

}  // namespace snake::py

PYBIND11_MODULE(_snakesweep, m) {
    namespace pyb = pybind11;
    using namespace snake;
    m.doc() = "snakesweep's libraries for Python: use the package `snakesweep` (docs/python.md).";
    m.attr("__version__") = SNAKESWEEP_VERSION;  // the CMake project's version, as --version and the files say
    pyb::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const RunStopped& e) {
            PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
        } catch (const ConfigError& e) {
            PyErr_SetString(PyExc_ValueError, py::without_place(e.what()).c_str());
        } catch (const InvalidSpec& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const out::OutputRefused& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const SweepError& e) {
            PyErr_SetString(e.status() == 2 ? PyExc_ValueError : PyExc_OSError, e.what());
        } catch (const out::H5WriteError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const out::H5Error& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const out::IoError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
    py::bind_simulate(m);
    py::bind_simulation(m);
    py::bind_series(m);
    py::bind_sweep(m);
    py::bind_read(m);
}
