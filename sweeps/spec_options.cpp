#include "sweeps/spec_options.hpp"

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

void add_spec_options(CLI::App& app, SpecOptions& opts) {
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
        const ParamInfo* info = &p;
        CLI::Validator range(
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
        app.add_option_function<std::string>(
               flag_name(name), [&opts, name](const std::string& s) { opts.values[name] = std::stod(s); }, help)
            ->check(range)
            ->type_name(p.kind == ParamInfo::Kind::integer ? "INT" : "NUMBER")
            ->group("Robot, controller, arena and numerics");
    }
    app.add_option("--car-k", opts.car_k, "per-car k, one value per car, head first [N] (e.g. 2,2,0.3,2,2)")
        ->delimiter(',')
        ->group("Heterogeneous trains and obstacles");
    app.add_option("--car-wheel-radius", opts.car_wheel_radius, "per-car wheel radius, one value per car [m]")
        ->delimiter(',')
        ->group("Heterogeneous trains and obstacles");
    app.add_option("--wall", opts.walls,
                   "static wall X,Y,LENGTH,ANGLE[,THICKNESS,HEIGHT] (centre on the ground, m; direction of its "
                   "long side, rad; defaults 0.3 m thick, 1 m high); repeatable")
        ->type_name("SPEC")
        ->group("Heterogeneous trains and obstacles");
    app.add_option("--box", opts.boxes,
                   "movable box X,Y,ANGLE[,SIZE_X,SIZE_Y,SIZE_Z,MASS] (m, rad, kg; defaults 0.2 x 0.4 x 0.2 m, "
                   "0.3 kg); repeatable")
        ->type_name("SPEC")
        ->group("Heterogeneous trains and obstacles");
}

void apply_spec_options(const SpecOptions& opts, SimSpec& spec) {
    for (const auto& [name, v] : opts.values) find_parameter(name)->set(spec, v);
    if (!opts.car_k.empty() || !opts.car_wheel_radius.empty()) {
        spec.per_car.assign(static_cast<std::size_t>(spec.cars), spec.car);
        auto fill = [&](const std::vector<double>& vals, const char* flag, double CarSpec::*field) {
            if (vals.empty()) return;
            if (static_cast<int>(vals.size()) != spec.cars)
                throw CLI::ValidationError(flag, "needs one value per car (" + std::to_string(spec.cars) + "), got " +
                                                     std::to_string(vals.size()));
            for (std::size_t i = 0; i < vals.size(); ++i) spec.per_car[i].*field = vals[i];
        };
        fill(opts.car_k, "--car-k", &CarSpec::k);
        fill(opts.car_wheel_radius, "--car-wheel-radius", &CarSpec::wheel_radius);
    }
    for (const std::string& w : opts.walls) {
        const auto v = parse_numbers("--wall", w, 4, 6);
        WallSpec ws;
        ws.x = v[0];
        ws.y = v[1];
        ws.length = v[2];
        ws.angle = v[3];
        if (v.size() > 4) ws.thickness = v[4];
        if (v.size() > 5) ws.height = v[5];
        spec.arena.walls.push_back(ws);
    }
    for (const std::string& b : opts.boxes) {
        const auto v = parse_numbers("--box", b, 3, 7);
        if (v.size() > 3 && v.size() < 7)
            throw CLI::ValidationError("--box", "takes 3 numbers (X,Y,ANGLE) or 7 (with SIZE_X,SIZE_Y,SIZE_Z,MASS), got '" + b + "'");
        BoxSpec bs;
        bs.x = v[0];
        bs.y = v[1];
        bs.angle = v[2];
        if (v.size() == 7) {
            bs.size_x = v[3];
            bs.size_y = v[4];
            bs.size_z = v[5];
            bs.mass = v[6];
        }
        spec.arena.boxes.push_back(bs);
    }
    const auto errors = spec.validate();
    if (!errors.empty()) {
        // Name the flag: "wheel_radius: must be ..." -> "--wheel-radius: must be ..."
        const std::string& e = errors.front();
        const std::string key = e.substr(0, e.find(':'));
        const std::string flag = find_parameter(key) ? flag_name(key) : key;
        throw CLI::ValidationError(flag, e.substr(e.find(':') + 2));
    }
}

}  // namespace snake
