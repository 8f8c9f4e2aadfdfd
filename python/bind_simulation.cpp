// Simulation: a running simulation for interactive experiments (quench k, kick a wheel, go
// on): engine/simulation.hpp's Simulation with its state saved and restored exactly.
#include "python/bindings.hpp"

#include "base/format.hpp"
#include "engine/simulation.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

namespace snake::py {

namespace {

/// The simulation and the drive it runs with now (set_drive changes one of k, a at a time).
struct PySimulation {
    std::unique_ptr<Simulation> sim;
    double k = 0, a = 0;
};

/// Steps `n` times with the GIL released, a few thousand at a time, stopping at a step
/// boundary on Ctrl-C (KeyboardInterrupt: the simulation stays valid).
void steps(PySimulation& s, long long n) {
    {
        pyb::gil_scoped_release free;
        Interrupts guard;
        for (long long i = 0; i < n && s.sim->status() == RunStatus::ok; ++i) {
            s.sim->step();
            if (i % 2048 == 2047 && Interrupts::requested()) throw RunStopped("stopped at t = " + std::to_string(s.sim->time()) + " s");
        }
    }
}

pyb::array_t<double> numbers(std::vector<double> v) {
    pyb::array_t<double> out(static_cast<pyb::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), out.mutable_data());
    return out;
}

}  // namespace

void bind_simulation(pyb::module_& m) {
    pyb::class_<SimulationState>(m, "SimulationState",
                                 "everything the next step depends on (exact: restoring it continues bit for bit)")
        .def_property_readonly("steps", [](const SimulationState& s) { return s.steps; })
        .def("__repr__", [](const SimulationState& s) { return "<SimulationState at step " + std::to_string(s.steps) + ">"; });

    pyb::class_<PySimulation>(m, "_Simulation")
        .def(pyb::init([](const std::string& text) {
                 const SimSpec spec = spec_of(text);
                 PySimulation s{std::make_unique<Simulation>(spec), spec.car.k, spec.controller.a};
                 return s;
             }),
             pyb::arg("text"))
        .def("step", [](PySimulation& s, long long n) {
            if (n < 0) throw pyb::value_error("step(n): n must be >= 0, got " + std::to_string(n));
            // the same time limit as advance() and a run's duration: step(10**12) ran for hours
            const double dt = s.sim->spec().numerics.dt;
            if (static_cast<double>(n) * dt > kMaxAdvanceSeconds)
                throw pyb::value_error("step(n): n x dt must be <= 1e7 s, got " + std::to_string(n) + " steps of " + exact(dt) +
                                       " s");
            steps(s, n);
        }, pyb::arg("n") = 1)
        .def("advance", [](PySimulation& s, double seconds) {
            if (!(seconds >= 0) || !(seconds <= kMaxAdvanceSeconds))  // as Simulation::advance: a run's longest duration
                throw pyb::value_error("advance(seconds): must be >= 0 and <= 1e7 s, got " + exact(seconds));
            steps(s, std::llround(seconds / s.sim->spec().numerics.dt));
        }, pyb::arg("seconds"))
        .def_property_readonly("time", [](const PySimulation& s) { return s.sim->time(); })
        .def_property_readonly("steps", [](const PySimulation& s) { return s.sim->steps(); })
        .def_property_readonly("dt", [](const PySimulation& s) { return s.sim->spec().numerics.dt; })
        .def_property_readonly("status", [](const PySimulation& s) { return std::string(to_string(s.sim->status())); })
        .def_property_readonly("message", [](const PySimulation& s) { return s.sim->message(); })
        .def_property_readonly("k", [](const PySimulation& s) { return s.k; })
        .def_property_readonly("a", [](const PySimulation& s) { return s.a; })
        .def("save_state", [](const PySimulation& s) { return s.sim->save_state(); })
        .def("restore_state", [](PySimulation& s, const SimulationState& st) { s.sim->restore_state(st); }, pyb::arg("state"))
        .def("set_drive", [](PySimulation& s, double k, double a) {
            s.sim->set_drive(k, a);
            s.k = k;
            s.a = a;
        }, pyb::arg("k"), pyb::arg("a"))
        .def("set_slope", [](PySimulation& s, double g) { s.sim->set_slope(g); }, pyb::arg("grade"))
        .def("perturb_wheel", [](PySimulation& s, int i, double dx, double dphi) { s.sim->perturb_wheel(i, dx, dphi); },
             pyb::arg("wheel"), pyb::arg("dx") = 0.0, pyb::arg("dphi") = 0.0)
        .def("clone", [](const PySimulation& s) { return PySimulation{s.sim->clone(), s.k, s.a}; })
        .def_property_readonly("wheels", [](const PySimulation& s) { return s.sim->wheels(); })
        .def("observe", [](const PySimulation& s) {
            std::vector<double> phi, omega, x, torque;
            for (int i = 0; i < s.sim->wheels(); ++i) {
                const WheelObservation w = s.sim->wheel(i);
                phi.push_back(w.phi);
                omega.push_back(w.omega);
                x.push_back(w.x);
                torque.push_back(w.torque);
            }
            double pos[3], vel[3];
            s.sim->centre_of_mass(pos, vel);
            pyb::dict d;
            d["t"] = s.sim->time();
            d["phi"] = numbers(phi);
            d["omega"] = numbers(omega);
            d["x"] = numbers(x);
            d["torque"] = numbers(torque);
            d["com"] = numbers({pos[0], pos[1], pos[2]});
            d["com_velocity"] = numbers({vel[0], vel[1], vel[2]});
            return d;
        });
}

}  // namespace snake::py
