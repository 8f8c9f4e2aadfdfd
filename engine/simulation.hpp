// One headless simulation of a train of cars driven by one-neuron wheel controllers.
//
// Each physics step (dt):
//   1. every wheel's angle phi (unwrapped, relative to its car) and rate omega are measured;
//   2. on controller steps, x <- cos(phi) + (x - cos(phi)) exp(-h/tau) and the wheel torque
//      R (k sin(phi)(tanh(a x) - cos(phi)) - f_w omega) is computed and held until the next;
//   3. the torque acts on the wheel about its axle and, opposite, on its car body; the two
//      passive joint springs tau = -C theta - D theta_dot act on yaw and pitch of each joint;
//   4. Bullet advances the world by exactly dt (no sub-stepping, no interpolation).
// The controller sees only its own wheel's angle and rate. A simulation owns its Bullet
// world: simulations share nothing and run on any thread; the same spec gives bit-identical
// results.
//
// Errors: the constructor throws InvalidSpec (below) listing every problem of the spec;
// restore_state throws InvalidSpec for a state of another world, advance for a span beyond
// kMaxAdvanceSeconds; a simulation that diverges
// does not throw: its status says so (run_record.hpp).
#pragma once

#include "engine/robot_spec.hpp"
#include "engine/run_record.hpp"
#include "engine/simulation_state.hpp"

#include <functional>
#include <memory>
#include <stdexcept>

namespace snake {

class InvalidSpec : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// A run stopped by its caller (Simulation::run's `stop`), at a step boundary: the
/// simulation stays valid and can go on.
class RunStopped : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct WheelObservation {
    double phi;    ///< rad, unwrapped measured angle
    double omega;  ///< rad/s
    double x;      ///< membrane potential
    double torque; ///< N m, currently applied
};

/// A settle check's answer: go on, or end the run now with its statistics over t >= from.
struct SettleVerdict {
    bool settled = false;
    double from = 0;     ///< s, the start of the settled statistics window
    std::string reason;  ///< becomes RunRecord::stop_reason ("settled: meandering")
};

/// What Simulation::run asks while it runs.
struct RunControl {
    /// Asked at every recorded sample; true throws RunStopped (a caller's interrupt).
    std::function<bool()> interrupt;
    /// s of simulated time between settle checks (0 or no `settled`: none). A check comes at
    /// the first recorded sample at or after each multiple of it.
    double check_every = 0;
    /// Shown the record so far (its statistics not yet filled).
    std::function<SettleVerdict(const RunRecord& so_far)> settled;
};

/// s: the longest span one advance() may take (the parameter table's longest duration).
inline constexpr double kMaxAdvanceSeconds = 1e7;

class Simulation {
public:
    /// Builds the world. Throws InvalidSpec listing every problem of the spec.
    explicit Simulation(const SimSpec& spec);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    /// One physics step. No-op once diverged.
    void step();
    /// Steps until time() has advanced by `seconds` (rounded to whole steps) or divergence.
    /// Throws InvalidSpec for a span that is not in [0, kMaxAdvanceSeconds].
    void advance(double seconds);
    /// Runs from now to spec.numerics.duration, recording at the record rate, and
    /// returns the record with statistics over t >= spec.numerics.transient. `stop`, if
    /// given, is asked at every recorded sample; true throws RunStopped (a caller's
    /// interrupt: Ctrl-C in Python). It does not change the record otherwise.
    RunRecord run(const std::function<bool()>& stop = {});
    /// The same with an early stop: every control.check_every s control.settled is asked,
    /// and a settled verdict ends the run there, with its statistics over t >= verdict.from
    /// (stop_reason says why). Without a `settled` this is run(control.interrupt).
    RunRecord run(const RunControl& control);

    /// Changes of a running simulation, for adiabatic continuation and twin runs. Each is
    /// logged with its step, so that replay_clone() replays it.
    /// Every wheel's rod constant k (N) and the neuron gain a; throws InvalidSpec outside the
    /// parameter table's ranges.
    void set_drive(double k, double a);
    /// The ground's grade (tilts gravity; uphill stays +x).
    void set_slope(double grade);
    /// Shifts wheel i's membrane potential by dx and its measured angle by dphi (rad): a
    /// perturbation of the controller's state, the physical wheel untouched. Throws InvalidSpec
    /// for no such wheel or a shift that is not finite.
    void perturb_wheel(int i, double dx, double dphi);
    /// Everything the next step depends on (engine/simulation_state.hpp). Costs a copy of
    /// the bodies, controllers and contact points.
    SimulationState save_state() const;
    /// Puts a saved state into this simulation, which must have been built from the same spec
    /// (else InvalidSpec); its continuation is then bit-identical to the saved one's. The
    /// state may be edited first (a displaced body, a shifted potential: a twin). Costs one
    /// collision detection.
    void restore_state(const SimulationState& state);
    /// An exact copy: a fresh world of the same spec with this one's state restored. Its
    /// continuation is bit-identical to this one's.
    std::unique_ptr<Simulation> clone() const;
    /// The same copy made the slow way, the oracle of restore_state in tests: a fresh world
    /// that replays the spec and every change (drives, slopes, perturbations, restores) up to
    /// the current step. Costs the steps simulated since the last restore.
    std::unique_ptr<Simulation> replay_clone() const;

    double time() const;
    long long steps() const;
    RunStatus status() const;
    const std::string& message() const;
    const SimSpec& spec() const;

    int wheels() const;
    WheelObservation wheel(int i) const;
    /// Centre of mass of the train (m) and its velocity (m/s).
    void centre_of_mass(double pos[3], double vel[3]) const;
    /// Centre of movable box i (m).
    void box_position(int i, double pos[3]) const;
    /// Contact points currently held by Bullet's manifolds (a cost diagnostic).
    int contact_points() const;
    /// Seconds of wall time spent inside Bullet's stepSimulation so far.
    double bullet_seconds() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Runs spec from the start and returns the record (convenience for one-shot runs).
RunRecord simulate(const SimSpec& spec);

}  // namespace snake
