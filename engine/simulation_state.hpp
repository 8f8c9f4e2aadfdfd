// The state of a running Simulation: everything its next step depends on, as plain numbers
// (SI units, world frame) plus Bullet's contact caches (opaque). Simulation::save_state()
// takes one; restore_state() puts it into any simulation built from the same spec, and that
// simulation then continues bit for bit as the original would (tests/engine/test_simulation_state.cpp).
//
// What "everything" is, and why it suffices:
// - every dynamic body's pose and velocity, and the copies Bullet carries between steps
//   (interpolation pose and velocities, the pose at the last collision detection);
// - every wheel controller's state (unwrapped and last wrapped angle, rate, membrane
//   potential, the torque held between controller steps, the axle) and its drive (k, a);
// - the ground's grade, the step count, the run's status, the start point of the health
//   check;
// - the contact manifolds: every cached point with its warm-start impulses (normal, both
//   friction rows), its features and its local positions on both bodies;
// - every joint row's impulse of the last step, where the next step's solver starts
//   (warm starting, engine/detail/contact_model.hpp, 6.).
// The order in which Bullet solves contacts and constraints is not state: the solver sorts
// them canonically every step (engine/detail/contact_model.hpp, 4.). Broadphase pairs and
// trees are not state either: they decide only which pairs are tested, never a result.
//
// Errors: plain data; restore_state (simulation.hpp) refuses a state of another world.
#pragma once

#include "engine/run_record.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace snake {

namespace detail {
struct ContactCache;  // Bullet's manifolds (engine/detail/contact_cache.hpp)
}

/// A rigid body as Bullet holds it.
struct BodyState {
    std::array<double, 9> basis{};             ///< rotation body -> world, row-major
    std::array<double, 3> origin{};            ///< m, centre of mass
    std::array<double, 3> velocity{};          ///< m/s
    std::array<double, 3> angular_velocity{};  ///< rad/s
    // Bullet's carried copies (only continuous collision detection reads them).
    std::array<double, 9> interpolation_basis{};
    std::array<double, 3> interpolation_origin{};
    std::array<double, 3> interpolation_velocity{};
    std::array<double, 3> interpolation_angular_velocity{};
    /// The pose at the start of the last step, where its collision detection ran.
    std::array<double, 9> collision_basis{};
    std::array<double, 3> collision_origin{};
    double deactivation_time = 0;  ///< s
};

/// One wheel's controller (engine/controller.hpp) and drive.
struct ControllerState {
    double phi = 0;         ///< rad, unwrapped measured angle
    double theta_prev = 0;  ///< rad, last wrapped hinge angle
    double omega = 0;       ///< rad/s, last measured rate
    double x = 0;           ///< membrane potential
    double torque = 0;      ///< N m, held until the next controller step
    std::array<double, 3> axle{};  ///< the car's +y in world at the last measurement
    double k = 0;           ///< N, rod constant
    double a = 0;           ///< neuron gain
};

struct SimulationState {
    /// Fingerprint of the world the state belongs to (bodies, masses, shapes, constraints):
    /// restore_state refuses a state of another world.
    std::uint64_t world_key = 0;
    std::vector<BodyState> bodies;         ///< dynamic bodies: car bodies, wheels, boxes (world order)
    std::vector<ControllerState> wheels;   ///< car 0 left, car 0 right, car 1 left, ...
    double slope = 0;                      ///< the ground's grade now
    long long steps = 0;                   ///< steps taken since the start (time = steps dt)
    RunStatus status = RunStatus::ok;
    std::string message;
    std::array<double, 3> start_com{};     ///< m, where the health check measures distance from
    std::shared_ptr<const detail::ContactCache> contacts;  ///< Bullet's manifolds; shared, immutable
    /// The last step's solver rows of each constraint, by constraint in the order the world
    /// was built: per row its impulse (N s, or N m s for an angular row) and its direction
    /// (6 numbers); empty: no rows.
    std::vector<std::vector<double>> joint_impulses;
};

}  // namespace snake
