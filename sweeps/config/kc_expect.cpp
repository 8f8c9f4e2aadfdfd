#include "sweeps/config/kc_expect.hpp"

#include "base/fnv1a.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/config/toml_limits.hpp"
#include "sweeps/config/toml_reader.hpp"

#include <map>
#include <set>

namespace snake {

namespace {

using namespace toml_reading;

/// A kc option of a case: its key and where it lives in KcOptions.
struct OptionKey {
    const char* name;
    double KcOptions::*plain;
    double KcCriterion::*criterion;
};
const std::vector<OptionKey>& option_table() {
    static const std::vector<OptionKey> t = {
        {"k_lo", &KcOptions::k_lo, nullptr},           {"k_hi", &KcOptions::k_hi, nullptr},
        {"tol", &KcOptions::tol, nullptr},             {"step", &KcOptions::cycle_step, nullptr},
        {"trial", nullptr, &KcCriterion::trial},       {"settle", nullptr, &KcCriterion::settle},
        {"window", nullptr, &KcCriterion::window},     {"moving_omega", nullptr, &KcCriterion::moving_omega},
        {"horizon", nullptr, &KcCriterion::horizon},   {"hold", nullptr, &KcCriterion::hold},
    };
    return t;
}

double& option_of(KcOptions& o, const OptionKey& k) { return k.plain ? o.*(k.plain) : o.criterion.*(k.criterion); }

class ExpectReader {
public:
    ExpectReader(const std::string& path) : r_(path) {}

    KcInterval interval(const toml::node& n, const std::string& key) const {
        KcInterval v;
        if (const toml::array* a = n.as_array()) {
            if (a->size() != 2) r_.fail(Reader::line_of(n), key, "expected [lo, hi] (two numbers, in N)");
            v.lo = r_.finite(*a->get(0), key);
            v.hi = r_.finite(*a->get(1), key);
        } else if (const toml::table* t = n.as_table()) {
            std::optional<double> value, rel;
            for (auto [k, x] : in_file_order(*t)) {
                const std::string ks(k->str());
                if (ks == "value") value = r_.finite(*x, key + ".value");
                else if (ks == "rel") rel = r_.finite(*x, key + ".rel");
                else r_.fail(Reader::line_of(*k), key + "." + ks, unknown("key", ks, {"value", "rel"}, false));
            }
            if (!value || !rel) r_.fail(Reader::line_of(n), key, "expected {value = V, rel = R} (both)");
            if (!(*rel > 0 && *rel < 1)) r_.fail(Reader::line_of(n), key + ".rel", "expected a fraction > 0 and < 1, got " + exact(*rel));
            v.lo = *value * (1 - *rel);
            v.hi = *value * (1 + *rel);
        } else {
            r_.fail(Reader::line_of(n), key, "expected [lo, hi] or {value = V, rel = R}, got " + Reader::type_name(n));
        }
        if (!(v.lo >= 0 && v.lo <= v.hi))
            r_.fail(Reader::line_of(n), key, "expected 0 <= lo <= hi, got [" + exact(v.lo) + ", " + exact(v.hi) + "]");
        return v;
    }

    KcExpectCase one(const toml::table& t, std::size_t index) {
        KcExpectCase c;
        c.line = Reader::line_of(t);
        const std::string where = "case[" + std::to_string(index) + "].";
        // the preset first, whatever the keys' order: every other key overrides it
        if (const toml::node* p = t.get("preset")) {
            if (!p->is_string()) r_.fail(Reader::line_of(*p), where + "preset", "expected one of: " + preset_names() + " (a string)");
            const Preset* preset = find_preset(*p->value<std::string>());
            if (!preset) r_.fail(Reader::line_of(*p), where + "preset", unknown_preset(*p->value<std::string>()));
            apply_preset(*preset, c.spec);
            c.preset = preset->name;
        }
        std::vector<std::string> known = {"name", "preset", "start", "cycle"};
        for (const OptionKey& o : option_table()) known.push_back(o.name);
        for (auto [k, n] : in_file_order(t)) {
            const std::string name(k->str()), key = where + name;
            if (name == "preset") continue;
            if (name == "name") {
                if (!n->is_string() || n->value<std::string>()->empty())
                    r_.fail(Reader::line_of(*n), key, "expected the case's name (a non-empty string)");
                c.name = *n->value<std::string>();
            } else if (name == "start" || name == "cycle") {
                (name == "start" ? c.start : c.cycle) = interval(*n, key);
            } else if (const auto o = std::find_if(option_table().begin(), option_table().end(),
                                                   [&](const OptionKey& x) { return name == x.name; });
                       o != option_table().end()) {
                option_of(c.options, *o) = r_.finite(*n, key);
            } else if (name.rfind("car_", 0) == 0) {
                if (name == "car_k") r_.fail(Reader::line_of(*k), key, "k is what kc searches (k_lo and k_hi bound it)");
                c.spec.per_car.push_back(car_list(r_, *k, *n, where));
            } else {
                const ParamInfo* p = find_parameter(name);
                if (!p) r_.fail(Reader::line_of(*k), key, unknown("key", name, known, true, parameter_names()) +
                                                             " or a key of the parameter table (snakesweep keys)");
                if (name == "k" || name == "duration" || name == "transient" || name == "early_stop")
                    r_.fail(Reader::line_of(*k), key,
                            name == "k" ? "k is what kc searches (k_lo and k_hi bound it)"
                                        : "a kc trial's length is trial, settle and window (no early stop)");
                const double v = r_.number(*n, key, p);
                p->set(c.spec, v);
                c.keys.emplace_back(name, v);
            }
        }
        if (c.name.empty()) r_.fail(c.line, where + "name", "missing: every case needs a name");
        if (!c.start && !c.cycle) r_.fail(c.line, where + "start", "missing: a case expects start = [lo, hi] and/or cycle = [lo, hi]");
        c.options.cycle = c.cycle.has_value();
        for (const SpecError& e : c.options.validate()) r_.fail(c.line, where + e.field, e.message);
        SimSpec check = c.spec;
        check.car.k = std::max(c.options.k_hi, 1e-9);
        for (const SpecError& e : check.validate())
            if (e.field != "k") r_.fail(c.line, where + e.field, e.message);
        return c;
    }

    std::vector<KcExpectCase> read(const std::string& text) {
        if (const TomlLimitProblem over = toml_limit_problem(text); over.line > 0) r_.fail(over.line, "", over.message);
        toml::table root;
        try {
            root = toml::parse(text);
        } catch (const toml::parse_error& e) {
            r_.fail(static_cast<int>(e.source().begin.line), "", std::string("not valid TOML: ") + std::string(e.description()));
        }
        std::vector<KcExpectCase> cases;
        std::map<std::string, int> names;
        for (auto [k, n] : in_file_order(root)) {
            const std::string key(k->str());
            if (key != "case") r_.fail(Reader::line_of(*k), key, unknown("table", key, {"case"}, false) + " ([[case]] tables)");
            const toml::array* a = n->as_array();
            if (!a || !a->is_array_of_tables()) r_.fail(Reader::line_of(*n), key, "expected [[case]] tables");
            for (const toml::node& e : *a) {
                KcExpectCase c = one(*e.as_table(), cases.size());
                if (names.count(c.name))
                    r_.fail(c.line, "case[" + std::to_string(cases.size()) + "].name",
                            "'" + c.name + "' names the case of line " + std::to_string(names[c.name]) + " too");
                names[c.name] = c.line;
                cases.push_back(std::move(c));
            }
        }
        if (cases.empty()) r_.fail(0, "", "no [[case]] table: nothing to check");
        return cases;
    }

private:
    Reader r_;
};

}  // namespace

std::string KcInterval::text() const { return "[" + exact(lo) + ", " + exact(hi) + "] N"; }

std::string KcExpectCase::hash_hex() const {
    std::string canon = "preset=" + preset + ";";
    for (const ParamInfo& p : parameter_table())
        if (std::string(p.name) != "k") canon += std::string(p.name) + "=" + exact(p.get(spec)) + ";";
    for (const CarList& l : spec.per_car) {
        canon += "car_" + l.field + "=";
        for (double v : l.values) canon += exact(v) + ",";
        canon += ";";
    }
    KcOptions o = options;
    for (const OptionKey& k : option_table()) canon += std::string(k.name) + "=" + exact(option_of(o, k)) + ";";
    if (start) canon += "start=" + start->text() + ";";
    if (cycle) canon += "cycle=" + cycle->text() + ";";
    Fnv1a h;
    h.add(canon);
    return hex16(h.value());
}

std::vector<KcExpectCase> parse_kc_expectations(const std::string& text, const std::string& path) {
    return ExpectReader(path).read(text);
}

std::vector<KcExpectCase> load_kc_expectations(const std::string& path) {
    return parse_kc_expectations(read_config_text(path), path);
}

const std::vector<std::string>& kc_option_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> v;
        for (const OptionKey& o : option_table()) v.push_back(o.name);
        return v;
    }();
    return keys;
}

}  // namespace snake
