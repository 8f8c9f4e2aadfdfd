#include "sweeps/cli/spec_options.hpp"

#include "base/format.hpp"
#include "engine/parameters.hpp"

#include <sstream>

namespace snake {

namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::vector<double> parse_numbers(const std::string& flag, const std::string& text, std::size_t min_n,
                                  std::size_t max_n) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
        if (used == 0 || used != item.size())
            throw CLI::ValidationError(flag, "'" + item + "' is not a number in '" + text + "'");
        out.push_back(v);
    }
    if (out.size() < min_n || out.size() > max_n)
        throw CLI::ValidationError(flag, "expects " + std::to_string(min_n) + (min_n == max_n ? "" : " to " + std::to_string(max_n)) +
                                             " comma-separated numbers, got '" + text + "'");
    return out;
}

}  // namespace

std::string flag_name(const std::string& parameter) {
    std::string f = "--" + parameter;
    for (char& c : f)
        if (c == '_') c = '-';
    return f;
}

CLI::Option* add_preset_check(CLI::Option* option) {
    return option
        ->check(CLI::Validator(
            [](std::string& text) {
                return find_preset(text) ? std::string() : unknown_preset(text);
            },
            "", ""))
        ->type_name("NAME");
}

namespace {

/// The number a parameter flag accepts: finite and within the parameter's range.
CLI::Validator parameter_range(const ParamInfo* info) {
    return CLI::Validator(
        [info](std::string& text) {
            double v = 0;
            std::size_t used = 0;
            try {
                v = std::stod(text, &used);
            } catch (const std::exception&) {
                return std::string("'" + text + "' is not a number");
            }
            if (used != text.size()) return std::string("'" + text + "' is not a number");
            return check_parameter(*info, v);
        },
        "", "");
}

void add_preset_option(CLI::App& app, SpecOptions& opts) {
    std::string preset_help = "named settings applied before every other flag:";
    for (const Preset& p : presets())
        preset_help += std::string(" ") + p.name + " (" + (p.same_as ? std::string("an older name of ") + p.same_as : p.help) + ");";
    preset_help.back() = '.';
    add_preset_check(app.add_option("--preset", opts.preset, preset_help))->group("Robot, controller, arena and numerics");
}


/// One flag per key of the parameter table, its help from the table (units, default, range).
void add_parameter_options(CLI::App& app, SpecOptions& opts) {
    const SimSpec defaults;
    for (const ParamInfo& p : parameter_table()) {
        std::string help = p.help;
        if (*p.units) help += " [" + std::string(p.units) + "]";
        const std::string name = p.name;
        if (p.kind == ParamInfo::Kind::flag) {
            app.add_flag_callback(flag_name(name), [&opts, name] { opts.values[name] = 1.0; }, help)
                ->group("Robot, controller, arena and numerics");
            continue;
        }
        help += " (default " + fmt(p.get(defaults)) + "; " +
                (p.lo_open ? "> " : ">= ") + fmt(p.lo) + ", <= " + fmt(p.hi) + ")";
        app.add_option_function<std::string>(
               flag_name(name), [&opts, name](const std::string& s) { opts.values[name] = std::stod(s); }, help)
            ->check(parameter_range(&p))
            ->type_name(p.kind == ParamInfo::Kind::integer ? "INT" : "NUMBER")
            ->group("Robot, controller, arena and numerics");
    }
}

/// The per-car lists and the walls, boxes and ramps.
void add_train_and_obstacle_options(CLI::App& app, SpecOptions& opts) {
    for (const ParamInfo* f : car_fields()) {
        const std::string field = f->name;
        app.add_option_function<std::vector<double>>(
               flag_name(car_list_key(*f)), [&opts, field](const std::vector<double>& v) { opts.car_lists[field] = v; },
               std::string("per-car ") + f->name + ", one value per car, head first [" + f->units + "]")
            ->delimiter(',')
            ->type_name("V0,V1,...")
            ->group("Heterogeneous trains and obstacles");
    }
    auto object_help = [](const auto& fields, std::size_t required, const char* what) {
        std::string h = std::string(what) + " ";
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (i == required) h += "[";
            std::string n = fields[i].name;
            for (char& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
            h += (i ? "," : "") + n;
        }
        h += "] (";
        for (std::size_t i = 0; i < fields.size(); ++i)
            h += std::string(i ? ", " : "") + fields[i].name + (*fields[i].units ? std::string(" ") + fields[i].units : "");
        return h + "); repeatable";
    };
    app.add_option("--wall", opts.walls, object_help(wall_fields(), kWallRequired, "static wall"))
        ->type_name("SPEC")
        ->group("Heterogeneous trains and obstacles");
    app.add_option("--box", opts.boxes, object_help(box_fields(), kBoxRequired, "movable box"))
        ->type_name("SPEC")
        ->group("Heterogeneous trains and obstacles");
    app.add_option("--ramp", opts.ramps, object_help(ramp_fields(), kRampRequired, "ramp (an inclined ground plane)"))
        ->type_name("SPEC")
        ->group("Heterogeneous trains and obstacles");
}

}  // namespace

void add_spec_options(CLI::App& app, SpecOptions& opts) {
    add_preset_option(app, opts);
    add_parameter_options(app, opts);
    add_train_and_obstacle_options(app, opts);
}

namespace {

template <class Object>
Object parse_object(const std::string& flag, const std::string& text, const std::vector<FieldInfo<Object>>& fields,
                    std::size_t required) {
    const auto v = parse_numbers(flag, text, required, fields.size());
    Object o;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string why = check_range(fields[i].range, v[i]);
        if (!why.empty()) throw CLI::ValidationError(flag, std::string(fields[i].name) + " " + why + " in '" + text + "'");
        o.*(fields[i].member) = v[i];
    }
    return o;
}

}  // namespace

void apply_spec_options(const SpecOptions& opts, SimSpec& spec) {
    if (!opts.preset.empty()) apply_preset(*find_preset(opts.preset), spec);
    for (const auto& [name, v] : opts.values) find_parameter(name)->set(spec, v);
    for (const auto& [field, vals] : opts.car_lists) {
        const std::string flag = flag_name("car_" + field);
        if (opts.values.count(field))
            throw CLI::ValidationError(flag, "gives " + field + " per car, and " + flag_name(field) +
                                                 " gives it for every car; give one of them");
        if (static_cast<int>(vals.size()) != spec.cars)
            throw CLI::ValidationError(flag, "needs one value per car (" + std::to_string(spec.cars) + "), got " +
                                                 std::to_string(vals.size()));
        spec.per_car.push_back({field, vals});
    }
    for (const std::string& w : opts.walls) spec.arena.walls.push_back(parse_object("--wall", w, wall_fields(), kWallRequired));
    for (const std::string& b : opts.boxes) spec.arena.boxes.push_back(parse_object("--box", b, box_fields(), kBoxRequired));
    for (const std::string& r : opts.ramps) spec.arena.ramps.push_back(parse_object("--ramp", r, ramp_fields(), kRampRequired));
    const auto errors = spec.validate();
    if (!errors.empty()) {
        // Name the flag: "wheel_radius: must be ..." -> "--wheel-radius: must be ..."
        const SpecError& e = errors.front();
        std::string flag = e.field;
        if (find_parameter(e.field)) flag = flag_name(e.field);
        else if (e.field.rfind("car_", 0) == 0) flag = flag_name(e.field);
        else if (e.field.rfind("wall", 0) == 0) flag = "--wall (" + e.field + ")";
        else if (e.field.rfind("box", 0) == 0) flag = "--box (" + e.field + ")";
        else if (e.field.rfind("ramp", 0) == 0) flag = "--ramp (" + e.field + ")";
        throw CLI::ValidationError(flag, e.message);
    }
}

std::pair<const ParamInfo*, std::vector<double>> parse_vary(const std::string& text, const std::string& searched) {
    const auto eq = text.find('=');
    const ParamInfo* p = eq == std::string::npos ? nullptr : find_parameter(text.substr(0, eq));
    if (!p) throw CLI::ValidationError("--vary", "expected NAME=V1,V2,... with NAME a parameter (snakesweep keys), got '" + text + "'");
    if (p->name == searched) throw CLI::ValidationError("--vary", searched + " is what this command changes itself");
    std::vector<double> values;
    std::stringstream ss(text.substr(eq + 1));
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v))
            throw CLI::ValidationError("--vary", "'" + item + "' is not a finite number");
        if (const std::string why = check_parameter(*p, v); !why.empty())
            throw CLI::ValidationError("--vary", std::string(p->name) + ": " + why);
        values.push_back(v);
    }
    if (values.empty()) throw CLI::ValidationError("--vary", "no values in '" + text + "'");
    return {p, values};
}


std::string VariedCases::value_text(std::size_t i) const { return parameter ? exact(values.at(i)) : std::string("0"); }

VariedCases varied_cases(const SimSpec& base, const std::string& vary, const std::string& searched) {
    VariedCases c;
    if (vary.empty()) {
        c.specs.push_back(base);
        return c;
    }
    auto [p, values] = parse_vary(vary, searched);
    c.parameter = p;
    c.values = values;
    for (double v : values) {
        SimSpec s = base;
        p->set(s, v);
        c.specs.push_back(s);
    }
    return c;
}

}  // namespace snake
