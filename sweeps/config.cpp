#include "sweeps/config.hpp"

#include "engine/parameters.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace snake {

namespace {

std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

class Reader {
public:
    Reader(const std::string& path) : path_(path) {}

    [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
        std::string where = path_;
        if (line > 0) where += ":" + std::to_string(line);
        throw ConfigError(where + ": " + (key.empty() ? "" : "key '" + key + "': ") + what);
    }

    static int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }
    static int line_of(const toml::key& k) { return static_cast<int>(k.source().begin.line); }

    /// A number (integer, float, or for flags a boolean) for parameter p.
    double number(const toml::node& n, const std::string& key, const ParamInfo* p) const {
        double v;
        if (n.is_boolean()) {
            if (p && p->kind != ParamInfo::Kind::flag)
                fail(line_of(n), key, "expected a number, got a boolean");
            v = *n.value<bool>() ? 1.0 : 0.0;
        } else if (n.is_integer()) {
            v = static_cast<double>(*n.value<std::int64_t>());
        } else if (n.is_floating_point()) {
            v = *n.value<double>();
        } else {
            fail(line_of(n), key,
                 std::string("expected ") + (p && p->kind == ParamInfo::Kind::flag ? "true or false" : "a number") +
                     ", got " + type_name(n));
        }
        if (p && p->kind == ParamInfo::Kind::flag && !n.is_boolean() && v != 0 && v != 1)
            fail(line_of(n), key, "expected true or false");
        if (p) {
            const std::string why = check_parameter(*p, v);
            if (!why.empty()) fail(line_of(n), key, why);
        }
        return v;
    }

    static std::string type_name(const toml::node& n) {
        switch (n.type()) {
            case toml::node_type::string: return "a string";
            case toml::node_type::integer: return "an integer";
            case toml::node_type::floating_point: return "a float";
            case toml::node_type::boolean: return "a boolean";
            case toml::node_type::array: return "an array";
            case toml::node_type::table: return "a table";
            default: return "a date or time";
        }
    }

    /// Values of a swept parameter: a list or a {from, to, step|num[, log]} table.
    std::vector<double> values(const toml::node& n, const std::string& key, const ParamInfo* p) const {
        std::vector<double> out;
        if (const toml::array* arr = n.as_array()) {
            for (const toml::node& e : *arr) out.push_back(number(e, key, p));
            if (out.empty()) fail(line_of(n), key, "empty list: expected at least one value");
            return out;
        }
        const toml::table* t = n.as_table();
        if (!t) fail(line_of(n), key, "expected a list of values or a range {from, to, step} / {from, to, num}, got " + type_name(n));
        for (auto&& [k, v] : *t) {
            const std::string ks(k.str());
            if (ks != "from" && ks != "to" && ks != "step" && ks != "num" && ks != "log")
                fail(line_of(k), key + "." + ks, "unknown range key: expected from, to, step, num or log");
            (void)v;
        }
        auto need = [&](const char* what) -> const toml::node& {
            const toml::node* x = t->get(what);
            if (!x) fail(line_of(n), key, std::string("range needs '") + what + "'");
            return *x;
        };
        const double from = number(need("from"), key + ".from", nullptr);
        const double to = number(need("to"), key + ".to", nullptr);
        const bool has_step = t->contains("step"), has_num = t->contains("num");
        if (has_step == has_num) fail(line_of(n), key, "range needs exactly one of 'step' and 'num'");
        bool log = false;
        if (const toml::node* l = t->get("log")) {
            if (!l->is_boolean()) fail(line_of(*l), key + ".log", "expected true or false, got " + type_name(*l));
            log = *l->value<bool>();
        }
        if (has_step) {
            if (log) fail(line_of(n), key, "'log' goes with 'num', not with 'step'");
            const double step = number(*t->get("step"), key + ".step", nullptr);
            if (step == 0) fail(line_of(*t->get("step")), key + ".step", "must not be 0");
            if ((to - from) * step < 0)
                fail(line_of(*t->get("step")), key + ".step",
                     "has the wrong sign: from " + num(from) + " to " + num(to) + " needs a step of sign " +
                         (to > from ? "+" : "-") + ", got " + num(step));
            out = expand_step(from, to, step);
        } else {
            const toml::node& nn = *t->get("num");
            if (!nn.is_integer()) fail(line_of(nn), key + ".num", "expected a whole number, got " + type_name(nn));
            const std::int64_t count = *nn.value<std::int64_t>();
            if (count < 1) fail(line_of(nn), key + ".num", "empty range: expected num >= 1, got " + std::to_string(count));
            if (count > 100000000) fail(line_of(nn), key + ".num", "expected num <= 1e8");
            if (log && !(from > 0 && to > 0)) fail(line_of(n), key, "a log range needs from > 0 and to > 0");
            out = expand_num(from, to, count, log);
        }
        if (p)
            for (double v : out) {
                const std::string why = check_parameter(*p, v);
                if (!why.empty()) fail(line_of(n), key, "range value " + num(v) + ": " + why);
            }
        return out;
    }

private:
    std::string path_;
};

// Entries of a table in file order (toml++ keeps tables sorted by key).
std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(const toml::table& t) {
    std::vector<std::pair<const toml::key*, const toml::node*>> v;
    for (auto&& [k, n] : t) v.emplace_back(&k, &n);
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
        const auto& sa = a.first->source().begin;
        const auto& sb = b.first->source().begin;
        return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
    });
    return v;
}

const ParamInfo* parameter_or_fail(const Reader& r, const toml::key& k, const std::string& section) {
    const std::string name(k.str());
    const ParamInfo* p = find_parameter(name);
    if (!p) {
        std::string known;
        for (const ParamInfo& q : parameter_table()) known += std::string(known.empty() ? "" : ", ") + q.name;
        r.fail(Reader::line_of(k), section + name, "unknown parameter; expected one of: " + known);
    }
    return p;
}

std::vector<double> number_list(const Reader& r, const toml::node& n, const std::string& key) {
    const toml::array* arr = n.as_array();
    if (!arr) r.fail(Reader::line_of(n), key, "expected a list of numbers, got " + Reader::type_name(n));
    std::vector<double> out;
    for (const toml::node& e : *arr) out.push_back(r.number(e, key, nullptr));
    return out;
}

template <class Spec>
std::vector<Spec> objects(const Reader& r, const toml::node& n, const std::string& key,
                          const std::vector<std::pair<const char*, double Spec::*>>& fields) {
    const toml::array* arr = n.as_array();
    if (!arr || !arr->is_array_of_tables())
        r.fail(Reader::line_of(n), key, "expected an array of tables ([[" + key + "]])");
    std::vector<Spec> out;
    for (const toml::node& e : *arr) {
        Spec s;
        for (auto&& [k, v] : *e.as_table()) {
            const std::string ks(k.str());
            auto it = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return ks == f.first; });
            if (it == fields.end()) {
                std::string known;
                for (const auto& f : fields) known += std::string(known.empty() ? "" : ", ") + f.first;
                r.fail(Reader::line_of(k), key + "." + ks, "unknown key; expected one of: " + known);
            }
            s.*(it->second) = r.number(v, key + "." + ks, nullptr);
        }
        out.push_back(s);
    }
    return out;
}

void apply(SimSpec& s, const std::string& name, double v) { find_parameter(name)->set(s, v); }

}  // namespace

std::vector<double> expand_step(double from, double to, double step) {
    const double n = std::floor((to - from) / step + 1e-9);
    std::vector<double> out;
    for (std::int64_t i = 0; i <= static_cast<std::int64_t>(n); ++i) out.push_back(from + static_cast<double>(i) * step);
    return out;
}

std::vector<double> expand_num(double from, double to, std::int64_t count, bool log) {
    std::vector<double> out;
    for (std::int64_t i = 0; i < count; ++i) {
        const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
        out.push_back(log ? std::exp(std::log(from) + f * (std::log(to) - std::log(from))) : from + f * (to - from));
    }
    out.front() = from;  // the endpoints exactly
    if (count > 1) out.back() = to;
    return out;
}

std::size_t SweepConfig::run_count() const {
    std::size_t n = 1;
    for (const Axis& a : axes) n *= a.size();
    return n;
}

std::vector<std::string> SweepConfig::swept() const {
    std::vector<std::string> out;
    for (const Axis& a : axes) out.insert(out.end(), a.names.begin(), a.names.end());
    return out;
}

std::vector<double> SweepConfig::swept_values(std::size_t id) const {
    std::vector<std::size_t> index(axes.size());
    for (std::size_t i = axes.size(); i-- > 0;) {
        index[i] = id % axes[i].size();
        id /= axes[i].size();
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < axes.size(); ++i)
        for (const auto& vals : axes[i].values) out.push_back(vals[index[i]]);
    return out;
}

SimSpec SweepConfig::run_spec(std::size_t id) const {
    SimSpec s = base;
    const auto names = swept();
    const auto vals = swept_values(id);
    for (std::size_t i = 0; i < names.size(); ++i) apply(s, names[i], vals[i]);
    if (!base.per_car.empty()) {
        // per-car lists keep their values; a swept k/wheel_radius does not override them
        if (static_cast<int>(s.per_car.size()) != s.cars) s.per_car.resize(static_cast<std::size_t>(s.cars), s.car);
    }
    return s;
}

std::string SweepConfig::hash_hex() const {
    char b[32];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(hash));
    return b;
}

SweepConfig parse_config(const std::string& text, const std::string& path) {
    Reader r(path);
    toml::table root;
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        r.fail(static_cast<int>(e.source().begin.line), "", "TOML syntax error: " + std::string(e.description()));
    }
    SweepConfig c;
    c.path = path;
    c.text = text;
    c.base.numerics.duration = kSweepDuration;
    c.base.numerics.transient = kSweepTransient;
    bool duration_set = false, transient_set = false;
    std::vector<double> car_k, car_wheel_radius;
    int car_list_line = 0;

    for (auto [k, n] : in_file_order(root)) {
        const std::string key(k->str());
        if (key == "name" || key == "description") {
            if (!n->is_string()) r.fail(Reader::line_of(*k), key, "expected a string, got " + Reader::type_name(*n));
            if (key == "name") c.name = *n->value<std::string>();
        } else if (key == "fixed") {
            const toml::table* t = n->as_table();
            if (!t) r.fail(Reader::line_of(*k), key, "expected a table [fixed]");
            for (auto [fk, fn] : in_file_order(*t)) {
                const std::string fname(fk->str());
                if (fname == "car_k" || fname == "car_wheel_radius") {
                    (fname == "car_k" ? car_k : car_wheel_radius) = number_list(r, *fn, "fixed." + fname);
                    car_list_line = Reader::line_of(*fk);
                    continue;
                }
                const ParamInfo* p = parameter_or_fail(r, *fk, "fixed.");
                apply(c.base, fname, r.number(*fn, "fixed." + fname, p));
                duration_set |= fname == "duration";
                transient_set |= fname == "transient";
            }
        } else if (key == "vary") {
            const toml::table* t = n->as_table();
            if (!t) r.fail(Reader::line_of(*k), key, "expected a table [vary]");
            for (auto [vk, vn] : in_file_order(*t)) {
                const ParamInfo* p = parameter_or_fail(r, *vk, "vary.");
                Axis a;
                a.names.push_back(std::string(vk->str()));
                a.values.push_back(r.values(*vn, "vary." + a.names[0], p));
                a.line = Reader::line_of(*vk);
                c.axes.push_back(a);
            }
        } else if (key == "zip") {
            const toml::array* arr = n->as_array();
            if (!arr || !arr->is_array_of_tables()) r.fail(Reader::line_of(*k), key, "expected [[zip]] tables");
            for (const toml::node& z : *arr) {
                Axis a;
                a.line = Reader::line_of(z);
                for (auto [zk, zn] : in_file_order(*z.as_table())) {
                    const ParamInfo* p = parameter_or_fail(r, *zk, "zip.");
                    a.names.push_back(std::string(zk->str()));
                    a.values.push_back(r.values(*zn, "zip." + a.names.back(), p));
                    if (a.values.back().size() != a.values.front().size())
                        r.fail(Reader::line_of(*zk), "zip." + a.names.back(),
                               "a zip group's lists must have equal lengths: " + std::to_string(a.values.back().size()) +
                                   " values here, " + std::to_string(a.values.front().size()) + " for '" + a.names[0] + "'");
                }
                if (a.names.empty()) r.fail(a.line, "zip", "empty [[zip]] group");
                c.axes.push_back(a);
            }
        } else if (key == "walls") {
            c.base.arena.walls = objects<WallSpec>(
                r, *n, "walls",
                {{"x", &WallSpec::x}, {"y", &WallSpec::y}, {"length", &WallSpec::length}, {"angle", &WallSpec::angle},
                 {"thickness", &WallSpec::thickness}, {"height", &WallSpec::height}});
        } else if (key == "boxes") {
            c.base.arena.boxes = objects<BoxSpec>(
                r, *n, "boxes",
                {{"x", &BoxSpec::x}, {"y", &BoxSpec::y}, {"angle", &BoxSpec::angle}, {"size_x", &BoxSpec::size_x},
                 {"size_y", &BoxSpec::size_y}, {"size_z", &BoxSpec::size_z}, {"mass", &BoxSpec::mass}});
        } else {
            r.fail(Reader::line_of(*k), key,
                   "unknown key; expected name, description, [fixed], [vary], [[zip]], [[walls]] or [[boxes]]");
        }
    }

    // A parameter may be swept once and not also be fixed twice over.
    std::vector<std::string> names = c.swept();
    for (std::size_t i = 0; i < names.size(); ++i)
        for (std::size_t j = i + 1; j < names.size(); ++j)
            if (names[i] == names[j]) r.fail(0, names[i], "is swept twice ([vary] and [[zip]] together name it twice)");

    if (!car_k.empty() || !car_wheel_radius.empty()) {
        c.base.per_car.assign(static_cast<std::size_t>(c.base.cars), c.base.car);
        for (auto [list, field, key] :
             {std::tuple{&car_k, &CarSpec::k, "fixed.car_k"}, std::tuple{&car_wheel_radius, &CarSpec::wheel_radius, "fixed.car_wheel_radius"}}) {
            if (list->empty()) continue;
            if (static_cast<int>(list->size()) != c.base.cars)
                r.fail(car_list_line, key,
                       "needs one value per car (" + std::to_string(c.base.cars) + "), got " + std::to_string(list->size()));
            for (std::size_t i = 0; i < list->size(); ++i) c.base.per_car[i].*field = (*list)[i];
        }
        for (const std::string& n : names)
            if (n == "cars") r.fail(car_list_line, "fixed.car_k", "per-car lists cannot be combined with a swept 'cars'");
    }

    // Check the runs themselves (cross-field rules such as transient < duration).
    const std::size_t n_runs = c.run_count();
    const std::size_t check = std::min<std::size_t>(n_runs, 2000000);
    for (std::size_t id = 0; id < check; ++id) {
        const auto errors = c.run_spec(id).validate();
        if (!errors.empty()) {
            const std::string& e = errors.front();
            const std::string field = e.substr(0, e.find(':'));
            r.fail(0, field, "run " + std::to_string(id) + ": " + e.substr(e.find(':') + 2));
        }
    }

    const double transient = c.base.numerics.transient, window = c.base.numerics.duration - transient;
    if (duration_set || transient_set) {
        bool swept_time = false;
        for (const std::string& n : names) swept_time |= n == "duration" || n == "transient";
        if (!swept_time && (transient < kMinTransient || window < kMinWindow))
            c.warnings.push_back(path + ": statistics over t in [" + num(transient) + ", " + num(c.base.numerics.duration) +
                                 "] s: the train needs 60-120 s to settle; steady-state statistics want about 300 s "
                                 "runs with the first 200 s discarded (transient >= " + num(kMinTransient) +
                                 " s, window >= " + num(kMinWindow) + " s)");
    }

    // Hash of the resolved config: every base parameter, per-car values, obstacles, axes.
    std::ostringstream canon;
    for (const ParamInfo& p : parameter_table()) canon << p.name << "=" << num(p.get(c.base)) << ";";
    for (const CarSpec& cs : c.base.per_car) canon << "car:" << num(cs.k) << "," << num(cs.wheel_radius) << ";";
    for (const WallSpec& w : c.base.arena.walls)
        canon << "wall:" << num(w.x) << "," << num(w.y) << "," << num(w.length) << "," << num(w.angle) << ","
              << num(w.thickness) << "," << num(w.height) << ";";
    for (const BoxSpec& b : c.base.arena.boxes)
        canon << "box:" << num(b.x) << "," << num(b.y) << "," << num(b.angle) << "," << num(b.size_x) << ","
              << num(b.size_y) << "," << num(b.size_z) << "," << num(b.mass) << ";";
    for (const Axis& a : c.axes) {
        canon << "axis";
        for (std::size_t p = 0; p < a.names.size(); ++p) {
            canon << ":" << a.names[p] << "=";
            for (double v : a.values[p]) canon << num(v) << ",";
        }
        canon << ";";
    }
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char ch : canon.str()) {
        h ^= ch;
        h *= 1099511628211ULL;
    }
    c.hash = h;
    return c;
}

SweepConfig load_config(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path + ": cannot read the config file");
    std::stringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw ConfigError(path + ": cannot read the config file");
    return parse_config(ss.str(), path);
}

}  // namespace snake
