#include "engine/parameters.hpp"

#include "base/constants.hpp"
#include "base/format.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace snake {

namespace {

using K = ParamInfo::Kind;

#define SNAKE_REAL(NAME, UNITS, HELP, LO, HI, OPEN, FIELD)                                   \
    ParamInfo {                                                                              \
        NAME, UNITS, HELP, K::real, LO, HI, OPEN, [](const SimSpec& s) { return double(s.FIELD); }, \
            [](SimSpec& s, double v) { s.FIELD = v; }                                        \
    }
#define SNAKE_CAR(NAME, UNITS, HELP, LO, HI, OPEN, FIELD)                                    \
    ParamInfo {                                                                              \
        NAME, UNITS, HELP, K::real, LO, HI, OPEN, [](const SimSpec& s) { return s.car.FIELD; },  \
            [](SimSpec& s, double v) { s.car.FIELD = v; }, &CarSpec::FIELD                   \
    }
#define SNAKE_INT(NAME, UNITS, HELP, LO, HI, FIELD)                                          \
    ParamInfo {                                                                              \
        NAME, UNITS, HELP, K::integer, LO, HI, false, [](const SimSpec& s) { return double(s.FIELD); }, \
            [](SimSpec& s, double v) { s.FIELD = static_cast<decltype(s.FIELD)>(std::llround(v)); } \
    }

ParamInfo limit(ParamInfo p) {
    p.affects_record = false;
    return p;
}

const std::vector<ParamInfo> kTable = {
    SNAKE_INT("cars", "", "number of cars in the train", 1, 1000, cars),
    SNAKE_CAR("k", "N", "spring constant k of the simulated rod (both wheels of a car)", 0, 1e6, false, k),
    SNAKE_REAL("a", "", "neuron gain a in y = tanh(a x)", 0, 1e3, false, controller.a),
    SNAKE_REAL("tau", "s", "membrane time constant", 0, 1e3, true, controller.tau),
    SNAKE_REAL("wheel_friction", "N s/rad", "wheel friction term f_w: torque = R (F - f_w omega)", 0, 1e3, false,
               controller.wheel_friction),
    SNAKE_REAL("phi0", "rad", "initial wheel angle (forward start: -pi/3)", -kTwoPi, kTwoPi, false, controller.phi0),
    SNAKE_REAL("x0", "", "initial membrane potential", -10, 10, false, controller.x0),
    ParamInfo{"reverse", "", "mirrored start phi0 -> -phi0: the train moves the other way", K::flag, 0, 1, false,
              [](const SimSpec& s) { return s.controller.reverse ? 1.0 : 0.0; },
              [](SimSpec& s, double v) { s.controller.reverse = v != 0; }},
    SNAKE_CAR("body_radius", "m", "car body radius (solid vertical cylinder)", 0, 10, true, body_radius),
    SNAKE_CAR("body_height", "m", "car body height", 0, 10, true, body_height),
    SNAKE_CAR("body_mass", "kg", "car body mass", 0, 1e6, true, body_mass),
    SNAKE_CAR("wheel_radius", "m", "wheel radius R (also the controller's torque arm)", 0, 10, true, wheel_radius),
    SNAKE_CAR("wheel_width", "m", "wheel width", 0, 10, true, wheel_width),
    SNAKE_CAR("wheel_mass", "kg", "wheel mass", 0, 1e6, true, wheel_mass),
    SNAKE_REAL("yaw_limit", "rad", "stops of the car-car yaw joint at +-yaw_limit", 0, 1.5, false, joint.yaw_limit),
    SNAKE_REAL("joint_stiffness", "N m/rad", "C of the passive car-car torsion springs (yaw and pitch)", 0, 1e6, false,
               joint.stiffness),
    SNAKE_REAL("joint_damping", "N m s/rad", "D of the passive car-car torsion springs", 0, 1e6, false, joint.damping),
    SNAKE_REAL("joint_erp", "", "error reduction per step of the car-car joints' locked axes and stops (ODE's world ERP)",
               0, 1, false, joint.erp),
    SNAKE_REAL("joint_cfm", "(m/s)/N", "compliance of the car-car joints' locked axes and stops (ODE's world CFM); 0 = rigid",
               0, 1, false, joint.cfm),
    SNAKE_REAL("gravity", "m/s^2", "gravitational acceleration", 0, 100, false, arena.gravity),
    SNAKE_REAL("slope", "", "grade g = tan(angle) of the ground, uphill along +x", -1, 1, false, arena.slope),
    SNAKE_REAL("heading", "rad", "initial heading of the head car from +x (uphill); pi = downhill", -kTwoPi, kTwoPi,
               false, arena.heading),
    SNAKE_REAL("friction", "", "Coulomb friction coefficient mu of every contact", 0, 10, false, arena.friction),
    SNAKE_REAL("contact_stiffness", "N/m", "stiffness of every contact point (soft contact); 0 = rigid", 0, 1e9, false,
               arena.contact_stiffness),
    SNAKE_REAL("contact_damping", "N s/m", "damping of every contact point", 0, 1e6, false, arena.contact_damping),
    SNAKE_REAL("contact_slip", "m/(N s)", "force-dependent slip of every friction row: v_t = slip F_t; 0 = none", 0, 10,
               false, arena.contact_slip),
    SNAKE_REAL("contact_layer", "m", "penetration a contact allows before it pushes back (surface layer)", 0, 0.1, false,
               arena.contact_layer),
    SNAKE_REAL("dt", "s", "physics time step", 1e-5, 0.02, false, numerics.dt),
    SNAKE_INT("control_every", "", "controller runs every n-th physics step", 1, 1000, numerics.control_every),
    SNAKE_INT("solver_iterations", "", "constraint solver iterations per step", 1, 1000, numerics.solver_iterations),
    SNAKE_REAL("warm_start", "", "fraction of its last step's impulse every solver row starts from; 0 = none", 0, 1,
               false, numerics.warm_start),
    SNAKE_REAL("duration", "s", "simulated time", 0, 1e7, true, numerics.duration),
    SNAKE_REAL("record_rate", "Hz", "samples per second in the record", 0, 1e5, true, numerics.record_rate),
    SNAKE_REAL("transient", "s", "initial time left out of the run's statistics", 0, 1e7, false, numerics.transient),
    ParamInfo{"early_stop", "", "end a run once it has provably settled (at rest or in a steady regular motion); "
              "sweeps default to true", K::flag, 0, 1, false,
              [](const SimSpec& s) { return s.numerics.early_stop ? 1.0 : 0.0; },
              [](SimSpec& s, double v) { s.numerics.early_stop = v != 0; }},
    limit(SNAKE_REAL("max_distance", "m", "a body further than this from the start: diverged", 0, 1e12, true,
                     numerics.max_distance)),
    limit(SNAKE_REAL("max_speed", "m/s", "a body faster than this: diverged", 0, 1e12, true, numerics.max_speed)),
    SNAKE_INT("seed", "", "replica id: 0 the exact start, s > 0 phi0 of every wheel shifted by ~1e-3 rad drawn from s", 0, 9007199254740992.0, seed),
};

#undef SNAKE_REAL
#undef SNAKE_CAR
#undef SNAKE_INT

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

constexpr Range kAnywhere{K::real, -1e9, 1e9, false};
constexpr Range kSize{K::real, 0, 1e6, true};

const std::vector<FieldInfo<WallSpec>> kWallFields = {
    {"x", "m", "centre on the ground", kAnywhere, &WallSpec::x},
    {"y", "m", "centre on the ground", kAnywhere, &WallSpec::y},
    {"length", "m", "along its own direction", kSize, &WallSpec::length},
    {"angle", "rad", "direction of the long side, from +x", kAnywhere, &WallSpec::angle},
    {"thickness", "m", "across", kSize, &WallSpec::thickness},
    {"height", "m", "above the ground", kSize, &WallSpec::height},
};

const std::vector<FieldInfo<BoxSpec>> kBoxFields = {
    {"x", "m", "centre on the ground", kAnywhere, &BoxSpec::x},
    {"y", "m", "centre on the ground", kAnywhere, &BoxSpec::y},
    {"angle", "rad", "yaw", kAnywhere, &BoxSpec::angle},
    {"size_x", "m", "edge length along its own x", kSize, &BoxSpec::size_x},
    {"size_y", "m", "edge length along its own y", kSize, &BoxSpec::size_y},
    {"size_z", "m", "height", kSize, &BoxSpec::size_z},
    {"mass", "kg", "mass", kSize, &BoxSpec::mass},
};

const std::vector<FieldInfo<RampSpec>> kRampFields = {
    {"x", "m", "a point of the foot line on the ground", kAnywhere, &RampSpec::x},
    {"y", "m", "a point of the foot line on the ground", kAnywhere, &RampSpec::y},
    {"angle", "rad", "direction the ramp rises, from +x", kAnywhere, &RampSpec::angle},
    {"grade", "", "tan of the incline against the ground", Range{K::real, 0, 10, true}, &RampSpec::grade},
};

template <class Object>
std::string text_of(const std::vector<Object>& objects, const std::vector<FieldInfo<Object>>& fields) {
    std::string out;
    for (const Object& o : objects) {
        if (!out.empty()) out += ";";
        for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + exact(o.*(fields[i].member));
    }
    return out;
}

template <class Object>
std::string format_of(const std::vector<FieldInfo<Object>>& fields) {
    std::string names, units;
    for (const auto& f : fields) {
        names += (names.empty() ? "" : ",") + std::string(f.name);
        if (units.find(f.units) == std::string::npos) units += (units.empty() ? "" : ", ") + std::string(f.units);
    }
    return names + ";... (" + units + ")";
}

}  // namespace

const std::vector<ParamInfo>& parameter_table() { return kTable; }

const std::vector<Preset>& presets() {
    static const std::vector<Preset> kPresets = {
        {"default", "the defaults: dt = 2 ms with 10 solver iterations, the faithful step of docs/validation/fidelity.md", {}, nullptr},
        {"reference", "dt = 1 ms with 10 solver iterations: the reference step of docs/validation/convergence.md, about 2x slower",
         {{"dt", 0.001}}, nullptr},
        {"fastest", "dt = 4 ms with 8 solver iterations: about 2x faster, less faithful (docs/validation/fidelity.md)",
         {{"dt", 0.004}, {"solver_iterations", 8}}, nullptr},
        // the names of files written before the 2 ms step became the default, with their meaning then
        {"fast", "", {}, "default"},
        {"faithful", "", {}, "reference"},
    };
    return kPresets;
}

const Preset* find_preset(const std::string& name) {
    for (const Preset& p : presets())
        if (name == p.name) return p.same_as ? find_preset(p.same_as) : &p;
    return nullptr;
}

std::string preset_names() {
    std::string out;
    for (const Preset& p : presets())
        if (!p.same_as) out += std::string(out.empty() ? "" : ", ") + p.name;
    return out;
}

std::string unknown_preset(const std::string& name) {
    return "unknown preset '" + name + "'; expected one of: " + preset_names();
}

void apply_preset(const Preset& preset, SimSpec& spec) {
    for (const auto& [name, v] : preset.values) find_parameter(name)->set(spec, v);
}

const ParamInfo* find_parameter(const std::string& name) {
    for (const ParamInfo& p : kTable)
        if (name == p.name) return &p;
    return nullptr;
}

std::vector<std::string> parameter_names() {
    std::vector<std::string> names;
    for (const ParamInfo& p : parameter_table()) names.push_back(p.name);
    return names;
}

std::string check_range(const Range& p, double v) {
    const bool ok_lo = p.lo_open ? v > p.lo : v >= p.lo;
    if (std::isfinite(v) && ok_lo && v <= p.hi && (p.kind == Range::Kind::real || v == std::round(v))) return {};
    std::string what = p.kind == Range::Kind::integer ? "must be a whole number " : "must be ";
    if (p.kind == Range::Kind::flag) return "must be true or false (1 or 0), got " + num(v);
    what += (p.lo_open ? "> " : ">= ") + num(p.lo) + " and <= " + num(p.hi);
    return what + ", got " + num(v);
}

std::string check_parameter(const ParamInfo& p, double v) { return check_range(p.range(), v); }

std::vector<const ParamInfo*> car_fields() {
    std::vector<const ParamInfo*> out;
    for (const ParamInfo& p : kTable)
        if (p.car_field) out.push_back(&p);
    return out;
}

const ParamInfo* find_car_field(const std::string& name) {
    const ParamInfo* p = find_parameter(name);
    return p && p->car_field ? p : nullptr;
}

std::string short_label(const ParamInfo& p) {
    // what an axis says (units are added from the table); the physics' words, as in help
    static const std::map<std::string, const char*> kShort = {
        {"k", "rod constant k"}, {"a", "neuron gain a"}, {"tau", "membrane time constant tau"},
        {"wheel_friction", "wheel friction"}, {"phi0", "initial wheel angle"}, {"x0", "initial potential x0"},
        {"body_radius", "body radius"}, {"body_height", "body height"}, {"body_mass", "body mass"},
        {"wheel_radius", "wheel radius"}, {"wheel_width", "wheel width"}, {"wheel_mass", "wheel mass"},
        {"yaw_limit", "yaw limit"}, {"joint_stiffness", "joint stiffness"}, {"joint_damping", "joint damping"},
        {"slope", "grade"}, {"heading", "initial heading"}, {"friction", "ground friction"},
        {"dt", "time step"}, {"record_rate", "record rate"}};
    const auto it = kShort.find(p.name);
    return it == kShort.end() ? std::string(p.name) : std::string(it->second);
}

std::string default_text(const ParamInfo& p) {
    if (std::string(p.name) == "transient") return "2/3 of duration";  // default_transient(duration)
    const SimSpec d;
    if (p.kind == ParamInfo::Kind::flag) return p.get(d) != 0 ? "true" : "false";
    return strprintf("%g", p.get(d));  // for reading: 6 significant digits
}

std::string car_list_key(const ParamInfo& field) { return std::string("car_") + field.name; }

double used_value(const ParamInfo& p, const SimSpec& s) {
    if (!p.car_field || !s.car_list(p.name)) return p.get(s);
    const double first = s.car_at(0).*(p.car_field);
    for (int i = 1; i < s.cars; ++i)
        if (s.car_at(i).*(p.car_field) != first) return std::nan("");
    return first;
}

std::string car_values_text(const SimSpec& s, const ParamInfo& field) {
    std::string out;
    for (int i = 0; i < s.cars; ++i) out += (i ? "," : "") + exact(s.car_at(i).*(field.car_field));
    return out;
}

const std::vector<FieldInfo<WallSpec>>& wall_fields() { return kWallFields; }
const std::vector<FieldInfo<BoxSpec>>& box_fields() { return kBoxFields; }
std::string objects_text(const std::vector<WallSpec>& walls) { return text_of(walls, kWallFields); }
std::string objects_text(const std::vector<BoxSpec>& boxes) { return text_of(boxes, kBoxFields); }
std::string objects_format(const std::vector<FieldInfo<WallSpec>>& f) { return format_of(f); }
std::string objects_format(const std::vector<FieldInfo<BoxSpec>>& f) { return format_of(f); }
const std::vector<FieldInfo<RampSpec>>& ramp_fields() { return kRampFields; }
std::string objects_text(const std::vector<RampSpec>& ramps) { return text_of(ramps, kRampFields); }
std::string objects_format(const std::vector<FieldInfo<RampSpec>>& f) { return format_of(f); }

}  // namespace snake
