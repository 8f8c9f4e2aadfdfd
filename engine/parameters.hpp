// The table of every scalar parameter of a SimSpec: name, units, meaning, allowed range,
// and how to read and write it. The command line, the sweep configs and the HDF5
// attributes are all generated from this one table, so a new parameter is added here once.
#pragma once

#include "engine/robot_spec.hpp"

#include <string>
#include <vector>

namespace snake {

struct ParamInfo {
    enum class Kind { real, integer, flag };
    const char* name;         ///< key in configs and HDF5 attributes, flag --name (with '-' for '_')
    const char* units;        ///< "" if dimensionless
    const char* help;
    Kind kind;
    double lo, hi;            ///< allowed range [lo, hi], or (lo, hi] if lo_open (flags: 0..1)
    bool lo_open;
    double (*get)(const SimSpec&);
    void (*set)(SimSpec&, double);
};

/// All scalar parameters, in a stable documented order.
const std::vector<ParamInfo>& parameter_table();
/// The entry named `name`, or nullptr.
const ParamInfo* find_parameter(const std::string& name);
/// "" if v is allowed for p, else what is expected ("must be > 0 and <= 10, got -1").
std::string check_parameter(const ParamInfo& p, double v);

}  // namespace snake
