// Definition structs of one simulation: robot, controller, arena, numerics.
//
// Every default is the reference model of docs/model.md, i.e. the
// numbers of the authors' original LPZRobots/ODE simulation. All lengths in m, masses
// in kg, times in s, angles in rad, torques in N m. A SimSpec is plain data: copy it,
// change a field, hand it to Simulation. validate() says what is wrong with it.
//
// Errors: plain data; validate() returns the problems (never throws); Simulation refuses an
// invalid spec with InvalidSpec (simulation.hpp).
#pragma once

#include <string>
#include <vector>

namespace snake {

/// Geometry and mass of one car (body + two wheels). Reference values of the original.
struct CarSpec {
    double body_radius = 0.08;   ///< m, solid cylinder with vertical axis
    double body_height = 0.06;   ///< m
    double body_mass = 1.0;      ///< kg
    double wheel_radius = 0.04;  ///< m, R; also the torque arm of the controller
    double wheel_width = 0.01;   ///< m, cylinder height along the axle
    double wheel_mass = 0.1;     ///< kg
    double k = 2.0;              ///< N, "spring constant" of this car's simulated rods (both wheels)
};

/// The passive two-axis joint between consecutive cars (yaw with stops, free pitch).
struct JointSpec {
    double yaw_limit = 0.7853981633974483;  ///< rad, stops at +-pi/4
    double stiffness = 1.0;                 ///< C, N m / rad, on yaw and on pitch
    double damping = 0.005;                 ///< D, N m s / rad
    /// Softness of the joint's constrained axes (the three linear ones and roll) and of its yaw
    /// stops, as ODE's world ERP and CFM of the original: a violated row is corrected by erp of
    /// its error per step and yields cfm of velocity per unit of constraint force. Where the
    /// train has coexisting snaking states (k = 1.5, 3) it changes which one a run settles in
    /// (docs/validation/fidelity.md). The wheel hinges stay rigid (docs/model.md).
    double erp = 0.3;      ///< ODE's world ERP of the original (Bullet's 6-dof default: 0.2)
    double cfm = 1.0e-4;   ///< (m/s)/N on linear axes, (rad/s)/(N m) on the angular ones; 0: rigid
};

/// The one-neuron controller of every wheel (paper Eqs. 1-2).
struct ControllerSpec {
    double a = 1.0;                     ///< neuron gain in y = tanh(a x)
    double tau = 0.05;                  ///< s, membrane time constant
    double wheel_friction = 0.002;      ///< f_w, N s / rad: torque = R (F - f_w omega)
    double phi0 = -1.0471975511965976;  ///< rad, initial wheel angle (-pi/3: forward start)
    double x0 = 0.0;                    ///< initial membrane potential
    bool reverse = false;               ///< mirrored start phi0 -> -phi0 (moves the other way)
};

struct WallSpec {
    double x = 0, y = 0;      ///< m, centre on the ground
    double length = 8.0;      ///< m, along its own direction
    double thickness = 0.3;   ///< m
    double height = 1.0;      ///< m
    double angle = 0.0;       ///< rad, direction of the wall's long side, from +x
};

/// A movable box; its friction with the ground is the ground's friction.
struct BoxSpec {
    double x = 0, y = 0;      ///< m, centre on the ground
    double size_x = 0.2, size_y = 0.4, size_z = 0.2;  ///< m, full edge lengths
    double mass = 0.3;        ///< kg
    double angle = 0.0;       ///< rad, yaw
};

/// A ramp: one more ground plane, rising from a foot line on the ground at a grade (relative
/// to the ground, which itself may be a slope). The ground is the union of the solid below
/// the plane z = 0 and below every ramp's plane, so a ramp meets the ground at its foot line
/// and two ramps meet along their intersection (a crease); behind its foot line a ramp lies
/// below the ground and touches nothing. Intersecting slopes are ramps.
struct RampSpec {
    double x = 0, y = 0;      ///< m, a point of the foot line on the ground
    double angle = 0.0;       ///< rad, the direction the ramp rises, from +x (the foot line is across it)
    double grade = 0.1;       ///< tan of the ramp's incline against the ground
};

/// Ground, slope, walls, boxes, ramps. The slope is modelled by tilting gravity: the ground is
/// the plane z = 0 of a frame whose +x points uphill, so an infinite slope needs no
/// geometry and walls and boxes stand on the slope.
struct ArenaSpec {
    double gravity = 9.8;          ///< m/s^2
    double slope = 0.0;            ///< grade g = tan(angle) of the ground; uphill is +x
    double heading = 0.0;          ///< rad, initial direction of the head car from +x (uphill); pi = downhill
    /// One substance for every contact (ground, walls, boxes, wheels, bodies), as in the
    /// original (engine/detail/contact_model.hpp); the values are per contact point.
    double friction = 0.64;             ///< Coulomb friction coefficient mu
    double contact_stiffness = 2000.0;  ///< N/m, soft normal contact (ODE's soft ERP/CFM); 0: rigid
    double contact_damping = 25.0;      ///< N s/m
    double contact_slip = 0.02;         ///< m/(N s), force-dependent slip of both friction rows: v_t = slip F_t
    double contact_layer = 0.001;       ///< m, penetration allowed before the contact pushes back (ODE's surface layer)
    std::vector<WallSpec> walls;
    std::vector<BoxSpec> boxes;
    std::vector<RampSpec> ramps;
};

/// Numerics and recording.
struct NumericsSpec {
    double dt = 0.002;             ///< s, physics step (the faithful step: docs/validation/fidelity.md)
    int control_every = 1;         ///< controller runs every n-th physics step
    int solver_iterations = 10;    ///< sequential-impulse iterations per step (docs/validation/convergence.md)
    double warm_start = 1.0;       ///< fraction of its last step's impulse each solver row starts
                                   ///< from (warm starting); 0: every row from zero
    double duration = 60.0;        ///< s, simulated time
    double record_rate = 100.0;    ///< Hz, samples per second written to the record
    double transient = 0.0;        ///< s, discarded from the run's summary statistics (0: none;
                                   ///< the front ends default to default_transient(duration))
    double max_distance = 1.0e4;   ///< m, a body further than this from the start: diverged
    double max_speed = 100.0;      ///< m/s, a body faster than this: diverged
    /// Ends a run before its duration once it has provably settled (Simulation::run's
    /// RunControl decides how; sweeps/run/early_stop.hpp). False here (simulate, Python, kc);
    /// a sweep's configs default to true.
    bool early_stop = false;
};

/// Per-car values of one car field: a heterogeneous train. The field is a car field of the
/// parameter table (engine/parameters.hpp: k, body_radius, ..., wheel_mass); its config key
/// is car_<field>, its flag --car-<field>.
struct CarList {
    std::string field;           ///< e.g. "k"
    std::vector<double> values;  ///< one per car, head first (size == cars)
};

/// A problem of a spec: the field (a parameter name, "car_k", "wall[0].x", ...) and what is wrong.
struct SpecError {
    std::string field;
    std::string message;
    std::string text() const { return field + ": " + message; }
};

/// The transient that the front ends (simulate, sweeps) leave out of a run's statistics
/// when none is given: two thirds of the duration, i.e. 200 s of the 300 s that a steady
/// state wants (the train takes 60-120 s to settle).
constexpr double default_transient(double duration) { return duration * 2.0 / 3.0; }

/// Everything one simulation needs.
struct SimSpec {
    int cars = 5;
    CarSpec car;                   ///< every car, for each field not listed in per_car
    std::vector<CarList> per_car;  ///< optional, at most one list per car field
    JointSpec joint;
    ControllerSpec controller;
    ArenaSpec arena;
    NumericsSpec numerics;
    /// Replica id. 0: the original's exact start. s > 0: every wheel's phi0 is shifted by a
    /// small deterministic amount drawn from s (normal, std 1e-3 rad): replicas over initial
    /// conditions; the same seed always gives the same run.
    unsigned long long seed = 0;

    /// The one place that decides what car i (0 = head) gets: for each field its per-car
    /// value where per_car lists that field, else the value in `car`.
    CarSpec car_at(int i) const;
    /// The per-car list of `field`, or nullptr.
    const CarList* car_list(const std::string& field) const;
    /// Empty if the spec is usable, else every problem.
    std::vector<SpecError> validate() const;
    /// Bytes the run's record takes while it is written (bytes): samples x recorded columns
    /// x 8, three times (the record, the arrays made of it, the writer's buffers).
    double record_bytes() const;
};

}  // namespace snake
