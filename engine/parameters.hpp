// The tables of every parameter of a SimSpec: name, units, meaning, allowed range, and how
// to read and write it. The command line, the sweep configs, validation, the HDF5
// attributes, the summary and the config hash are all generated from these tables, so a
// new parameter (or a new field of a wall or a box) is added here once.
//
// Errors: throws nothing but std::bad_alloc; a value out of range is reported by
// check_parameter as text, a bad spec by SimSpec::validate.
#pragma once

#include "engine/robot_spec.hpp"

#include <string>
#include <utility>
#include <vector>

namespace snake {

/// The allowed values of a number: [lo, hi], or (lo, hi] if lo_open; whole numbers for
/// integers, 0 or 1 for flags.
struct Range {
    enum class Kind { real, integer, flag };
    Kind kind = Kind::real;
    double lo = 0, hi = 0;
    bool lo_open = false;
};

/// "" if v is allowed, else what is expected ("must be > 0 and <= 10, got -1").
std::string check_range(const Range& r, double v);

struct ParamInfo {
    using Kind = Range::Kind;
    const char* name;         ///< key in configs and HDF5 attributes, flag --name (with '-' for '_')
    const char* units;        ///< "" if dimensionless
    const char* help;
    Kind kind;
    double lo, hi;            ///< allowed range [lo, hi], or (lo, hi] if lo_open (flags: 0..1)
    bool lo_open;
    double (*get)(const SimSpec&);
    void (*set)(SimSpec&, double);
    /// The CarSpec member for a car field (one that may also be given per car, as
    /// car_<name>), else nullptr.
    double CarSpec::*car_field = nullptr;
    /// False for the few keys that cannot change a healthy run's record (limits that only
    /// end a run that exceeds them); documented in docs/config.md.
    bool affects_record = true;

    Range range() const { return {kind, lo, hi, lo_open}; }
};

/// All scalar parameters, in a stable documented order.
const std::vector<ParamInfo>& parameter_table();
/// The entry named `name`, or nullptr.
const ParamInfo* find_parameter(const std::string& name);
/// Every parameter's name, in table order (for messages: "did you mean", "expected one of").
std::vector<std::string> parameter_names();
/// "" if v is allowed for p, else what is expected.
std::string check_parameter(const ParamInfo& p, double v);

/// A named set of parameter values, applied before every value given explicitly (a config's
/// [fixed] and [vary] keys, the command line's flags). The defaults are the faithful 2 ms step
/// (docs/validation/fidelity.md); "reference" is the 1 ms step the convergence study converges
/// to (docs/validation/convergence.md), "fastest" trades fidelity for speed; their fidelity
/// figures are in docs/validation/fidelity.md, their speed in docs/validation/benchmarks.md.
struct Preset {
    const char* name;
    const char* help;
    std::vector<std::pair<const char*, double>> values;  ///< parameter name -> value
    const char* same_as;  ///< an older name: the preset it names (nullptr for a preset of its own)
};
/// Every preset: "default" (no values), "reference" and "fastest"; and the older names "fast"
/// (= default, the 2 ms step before it became the default) and "faithful" (= reference, the
/// defaults before), so that a file written then runs as it did.
const std::vector<Preset>& presets();
/// The preset named `name` (an older name: the preset it stands for), or nullptr.
const Preset* find_preset(const std::string& name);
/// "default, reference, fastest": the names, for messages (the older names are accepted, not listed).
std::string preset_names();
/// "unknown preset 'quick'; expected one of: default, reference, fastest".
std::string unknown_preset(const std::string& name);
/// Sets every value of the preset in `spec`.
void apply_preset(const Preset& preset, SimSpec& spec);

/// The car fields of the table (k, body_radius, ..., wheel_mass), in table order.
std::vector<const ParamInfo*> car_fields();
/// The car field named `name` ("k"), or nullptr.
const ParamInfo* find_car_field(const std::string& name);
/// The default of p as the front ends apply it, for people: "2/3 of duration" for transient
/// (default_transient: simulate, run and Python use it where none is given), "true"/"false"
/// for a flag, else the value of a default SimSpec (6 significant digits).
std::string default_text(const ParamInfo& p);
/// A figure's axis name of p, without units: "rod constant k", "neuron gain a", "grade" (the
/// name itself where the table has no shorter words: "cars", "seed").
std::string short_label(const ParamInfo& p);
/// Key of a per-car list in configs, attributes and the summary: "car_" + field.
std::string car_list_key(const ParamInfo& field);

/// The value of p that the physics uses: for a car field given per car, the cars' common
/// value if they all share one, else NaN (the per-car values are in car_<name>).
double used_value(const ParamInfo& p, const SimSpec& s);
/// Car i's value of every car field, head first, as "v0,v1,..." (round-trip precision).
std::string car_values_text(const SimSpec& s, const ParamInfo& field);

/// One number field of an arena object (a wall or a box).
template <class Object>
struct FieldInfo {
    const char* name;
    const char* units;
    const char* help;
    Range range;
    double Object::*member;
};

/// Fields of a wall, in the order of the --wall flag and the "walls" attribute; the first
/// kWallRequired are required on the command line.
const std::vector<FieldInfo<WallSpec>>& wall_fields();
constexpr std::size_t kWallRequired = 4;
/// Fields of a movable box, in the order of the --box flag; the first kBoxRequired required.
const std::vector<FieldInfo<BoxSpec>>& box_fields();
constexpr std::size_t kBoxRequired = 3;

/// Fields of a ramp (an inclined ground plane), in the order of the --ramp flag; the first
/// kRampRequired required.
const std::vector<FieldInfo<RampSpec>>& ramp_fields();
constexpr std::size_t kRampRequired = 3;

/// "f1,f2,...;f1,f2,..." of every object, round-trip precision, fields in table order.
std::string objects_text(const std::vector<WallSpec>& walls);
std::string objects_text(const std::vector<BoxSpec>& boxes);
std::string objects_text(const std::vector<RampSpec>& ramps);
/// "x,y,length,angle,thickness,height;... (m, rad)": the layout of objects_text.
std::string objects_format(const std::vector<FieldInfo<WallSpec>>& fields);
std::string objects_format(const std::vector<FieldInfo<BoxSpec>>& fields);
std::string objects_format(const std::vector<FieldInfo<RampSpec>>& fields);

}  // namespace snake
