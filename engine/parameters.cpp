#include "engine/parameters.hpp"

#include <cmath>
#include <sstream>

namespace snake {

namespace {

using K = ParamInfo::Kind;
constexpr double kTwoPi = 6.283185307179586;

#define SNAKE_REAL(NAME, UNITS, HELP, LO, HI, OPEN, FIELD)                                   \
    ParamInfo {                                                                              \
        NAME, UNITS, HELP, K::real, LO, HI, OPEN, [](const SimSpec& s) { return double(s.FIELD); }, \
            [](SimSpec& s, double v) { s.FIELD = v; }                                        \
    }
#define SNAKE_INT(NAME, UNITS, HELP, LO, HI, FIELD)                                          \
    ParamInfo {                                                                              \
        NAME, UNITS, HELP, K::integer, LO, HI, false, [](const SimSpec& s) { return double(s.FIELD); }, \
            [](SimSpec& s, double v) { s.FIELD = static_cast<decltype(s.FIELD)>(std::llround(v)); } \
    }

const std::vector<ParamInfo> kTable = {
    SNAKE_INT("cars", "", "number of cars in the train", 1, 1000, cars),
    SNAKE_REAL("k", "N", "spring constant k of the simulated rod (every wheel)", 0, 1e6, false, car.k),
    SNAKE_REAL("a", "", "neuron gain a in y = tanh(a x)", 0, 1e3, false, controller.a),
    SNAKE_REAL("tau", "s", "membrane time constant", 0, 1e3, true, controller.tau),
    SNAKE_REAL("wheel_friction", "N s/rad", "wheel friction term f_w: torque = R (F - f_w omega)", 0, 1e3, false,
               controller.wheel_friction),
    SNAKE_REAL("phi0", "rad", "initial wheel angle (forward start: -pi/3)", -kTwoPi, kTwoPi, false, controller.phi0),
    SNAKE_REAL("x0", "", "initial membrane potential", -10, 10, false, controller.x0),
    ParamInfo{"reverse", "", "mirrored start phi0 -> -phi0: the train moves the other way", K::flag, 0, 1, false,
              [](const SimSpec& s) { return s.controller.reverse ? 1.0 : 0.0; },
              [](SimSpec& s, double v) { s.controller.reverse = v != 0; }},
    SNAKE_REAL("body_radius", "m", "car body radius (solid vertical cylinder)", 0, 10, true, car.body_radius),
    SNAKE_REAL("body_height", "m", "car body height", 0, 10, true, car.body_height),
    SNAKE_REAL("body_mass", "kg", "car body mass", 0, 1e6, true, car.body_mass),
    SNAKE_REAL("wheel_radius", "m", "wheel radius R (also the controller's torque arm)", 0, 10, true, car.wheel_radius),
    SNAKE_REAL("wheel_width", "m", "wheel width", 0, 10, true, car.wheel_width),
    SNAKE_REAL("wheel_mass", "kg", "wheel mass", 0, 1e6, true, car.wheel_mass),
    SNAKE_REAL("yaw_limit", "rad", "stops of the car-car yaw joint at +-yaw_limit", 0, 1.5, false, joint.yaw_limit),
    SNAKE_REAL("joint_stiffness", "N m/rad", "C of the passive car-car torsion springs (yaw and pitch)", 0, 1e6, false,
               joint.stiffness),
    SNAKE_REAL("joint_damping", "N m s/rad", "D of the passive car-car torsion springs", 0, 1e6, false, joint.damping),
    SNAKE_REAL("gravity", "m/s^2", "gravitational acceleration", 0, 100, false, arena.gravity),
    SNAKE_REAL("slope", "", "grade g = tan(angle) of the ground, uphill along +x", -1, 1, false, arena.slope),
    SNAKE_REAL("heading", "rad", "initial heading of the head car from +x (uphill); pi = downhill", -kTwoPi, kTwoPi,
               false, arena.heading),
    SNAKE_REAL("friction", "", "wheel-ground Coulomb friction coefficient mu", 0, 10, false, arena.friction),
    SNAKE_REAL("contact_stiffness", "N/m", "ground contact stiffness (soft contact); 0 = rigid", 0, 1e9, false,
               arena.contact_stiffness),
    SNAKE_REAL("contact_damping", "N s/m", "ground contact damping", 0, 1e6, false, arena.contact_damping),
    SNAKE_REAL("dt", "s", "physics time step", 1e-5, 0.02, false, numerics.dt),
    SNAKE_INT("control_every", "", "controller runs every n-th physics step", 1, 1000, numerics.control_every),
    SNAKE_INT("solver_iterations", "", "constraint solver iterations per step", 1, 1000, numerics.solver_iterations),
    SNAKE_REAL("duration", "s", "simulated time", 0, 1e7, true, numerics.duration),
    SNAKE_REAL("record_rate", "Hz", "samples per second in the record", 0, 1e5, true, numerics.record_rate),
    SNAKE_REAL("transient", "s", "initial time left out of the run's statistics", 0, 1e7, false, numerics.transient),
    SNAKE_REAL("max_distance", "m", "a body further than this from the start: diverged", 0, 1e12, true,
               numerics.max_distance),
    SNAKE_REAL("max_speed", "m/s", "a body faster than this: diverged", 0, 1e12, true, numerics.max_speed),
    SNAKE_INT("seed", "", "replica id: 0 the exact start, s > 0 phi0 of every wheel shifted by ~1e-3 rad drawn from s", 0, 9007199254740992.0, seed),
};

#undef SNAKE_REAL
#undef SNAKE_INT

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

const std::vector<ParamInfo>& parameter_table() { return kTable; }

const ParamInfo* find_parameter(const std::string& name) {
    for (const ParamInfo& p : kTable)
        if (name == p.name) return &p;
    return nullptr;
}

std::string check_parameter(const ParamInfo& p, double v) {
    const bool ok_lo = p.lo_open ? v > p.lo : v >= p.lo;
    if (std::isfinite(v) && ok_lo && v <= p.hi &&
        (p.kind == ParamInfo::Kind::real || v == std::round(v)))
        return {};
    std::string what = p.kind == ParamInfo::Kind::integer ? "must be a whole number " : "must be ";
    if (p.kind == ParamInfo::Kind::flag) return "must be true or false (1 or 0), got " + num(v);
    what += (p.lo_open ? "> " : ">= ") + num(p.lo) + " and <= " + num(p.hi);
    return what + ", got " + num(v);
}

}  // namespace snake
