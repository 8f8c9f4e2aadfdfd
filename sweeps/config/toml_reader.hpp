// The TOML reading helpers the config readers share (a sweep config, config_toml.cpp; an
// expectations file of `kc --check`, kc_expect.cpp): numbers checked against the parameter
// table, ranges, "unknown key; did you mean", per-car lists, with the file and line in every
// message. Private to sweeps/config/.
//
// Errors: every failure throws ConfigError ("FILE:LINE: key 'k': expected ...").
#pragma once

#include "sweeps/config/config.hpp"

#include "base/format.hpp"
#include "base/suggest.hpp"
#include "engine/parameters.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace snake::toml_reading {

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
            // beyond 2^53 a double no longer holds every whole number: 9007199254740993 would
            // be read as ...992 and pass a check it fails
            const std::int64_t i = *n.value<std::int64_t>();
            if (i > (std::int64_t{1} << 53) || i < -(std::int64_t{1} << 53))
                fail(line_of(n), key, "expected a whole number of at most 2^53 = 9007199254740992 in magnitude, got " +
                                          std::to_string(i));
            v = static_cast<double>(i);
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

    /// A finite number (range ends and steps).
    double finite(const toml::node& n, const std::string& key) const {
        const double v = number(n, key, nullptr);
        if (!std::isfinite(v)) fail(line_of(n), key, "expected a finite number, got " + exact(v));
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
            // one kind of value per list: [false, true, 1] is a slip, not three flags
            const toml::node* first = arr->empty() ? nullptr : arr->get(0);
            for (const toml::node& e : *arr)
                if (first && e.is_boolean() != first->is_boolean())
                    fail(line_of(e), key, "a list of one kind of value: " + type_name(e) + " among " +
                                              (first->is_boolean() ? "booleans" : "numbers"));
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
        const double from = finite(need("from"), key + ".from");
        const double to = finite(need("to"), key + ".to");
        const bool has_step = t->contains("step"), has_num = t->contains("num");
        if (has_step == has_num) fail(line_of(n), key, "range needs exactly one of 'step' and 'num'");
        bool log = false;
        if (const toml::node* l = t->get("log")) {
            if (!l->is_boolean()) fail(line_of(*l), key + ".log", "expected true or false, got " + type_name(*l));
            log = *l->value<bool>();
        }
        if (has_step) {
            if (log) fail(line_of(n), key, "'log' goes with 'num', not with 'step'");
            const double step = finite(*t->get("step"), key + ".step");
            if (step == 0) fail(line_of(*t->get("step")), key + ".step", "must not be 0");
            if ((to - from) * step < 0)
                fail(line_of(*t->get("step")), key + ".step",
                     "has the wrong sign: from " + exact(from) + " to " + exact(to) + " needs a step of sign " +
                         (to > from ? "+" : "-") + ", got " + exact(step));
            // count before expanding: a tiny step must be refused at once, not after it ran out of memory
            const double count = std::floor((to - from) / step + 1e-9) + 1;
            if (!(count <= static_cast<double>(kMaxAxisValues)))
                fail(line_of(*t->get("step")), key + ".step",
                     "gives " + exact(count) + " values; an axis holds at most " + std::to_string(kMaxAxisValues));
            out = expand_step(from, to, step);
        } else {
            const toml::node& nn = *t->get("num");
            if (!nn.is_integer()) fail(line_of(nn), key + ".num", "expected a whole number, got " + type_name(nn));
            const std::int64_t count = *nn.value<std::int64_t>();
            if (count < 1) fail(line_of(nn), key + ".num", "empty range: expected num >= 1, got " + std::to_string(count));
            if (count > static_cast<std::int64_t>(kMaxAxisValues))
                fail(line_of(nn), key + ".num", "expected num <= " + std::to_string(kMaxAxisValues) + ", got " + std::to_string(count));
            if (log && !(from > 0 && to > 0)) fail(line_of(n), key, "a log range needs from > 0 and to > 0");
            out = expand_num(from, to, count, log);
        }
        if (p)
            for (double v : out) {
                const std::string why = check_parameter(*p, v);
                if (!why.empty()) fail(line_of(n), key, "range value " + exact(v) + ": " + why);
            }
        return out;
    }

private:
    std::string path_;
};

// Entries of a table in file order (toml++ keeps tables sorted by key).
inline std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order(const toml::table& t) {
    std::vector<std::pair<const toml::key*, const toml::node*>> v;
    for (auto&& [k, n] : t) v.emplace_back(&k, &n);
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
        const auto& sa = a.first->source().begin;
        const auto& sb = b.first->source().begin;
        return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
    });
    return v;
}

/// "unknown KIND; did you mean 'x'? expected one of: a, b, c" (`one_of` false: "expected a, b
/// or c"); the suggestion from `names` and `also` (words a reader may have meant elsewhere).
inline std::string unknown(const char* kind, const std::string& word, const std::vector<std::string>& names, bool one_of = true,
                    std::vector<std::string> also = {}) {
    std::string known;
    for (std::size_t i = 0; i < names.size(); ++i)
        known += (i == 0 ? "" : !one_of && i + 1 == names.size() ? " or " : ", ") + names[i];
    also.insert(also.begin(), names.begin(), names.end());
    return std::string("unknown ") + kind + "; " + did_you_mean(word, also) + (one_of ? "expected one of: " : "expected ") + known;
}

inline const ParamInfo* parameter_or_fail(const Reader& r, const toml::key& k, const std::string& section) {
    const std::string name(k.str());
    const ParamInfo* p = find_parameter(name);
    if (!p) {
        const std::vector<std::string> names = parameter_names();
        std::vector<std::string> lists;
        for (const ParamInfo* f : car_fields()) lists.push_back(car_list_key(*f));
        r.fail(Reader::line_of(k), section + name, unknown("parameter", name, names, true, lists));
    }
    return p;
}

template <class Object>
std::vector<Object> objects(const Reader& r, const toml::node& n, const std::string& key,
                            const std::vector<FieldInfo<Object>>& fields) {
    const toml::array* arr = n.as_array();
    if (!arr || !arr->is_array_of_tables())
        r.fail(Reader::line_of(n), key, "expected an array of tables ([[" + key + "]])");
    std::vector<Object> out;
    for (const toml::node& e : *arr) {
        Object s;
        for (auto&& [k, v] : *e.as_table()) {
            const std::string ks(k.str());
            auto it = std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return ks == f.name; });
            if (it == fields.end()) {
                std::vector<std::string> names;
                for (const auto& f : fields) names.push_back(f.name);
                r.fail(Reader::line_of(k), key + "." + ks, unknown("key", ks, names));
            }
            const double x = r.number(v, key + "." + ks, nullptr);
            const std::string why = check_range(it->range, x);
            if (!why.empty()) r.fail(Reader::line_of(v), key + "." + ks, why);
            s.*(it->member) = x;
        }
        out.push_back(s);
    }
    return out;
}

/// A per-car list car_<field> = [v0, v1, ...] (key: its name as written; section: "fixed." or "").
inline CarList car_list(const Reader& r, const toml::key& k, const toml::node& n, const std::string& section) {
    const std::string name(k.str());
    const ParamInfo* f = find_car_field(name.substr(4));
    if (!f) {
        std::string known;
        for (const ParamInfo* q : car_fields()) known += (known.empty() ? "" : ", ") + car_list_key(*q);
        r.fail(Reader::line_of(k), section + name, "unknown per-car list; expected one of: " + known);
    }
    const toml::array* arr = n.as_array();
    if (!arr) r.fail(Reader::line_of(n), section + name, "expected a list of numbers, one per car, got " + Reader::type_name(n));
    CarList l{f->name, {}};
    for (const toml::node& e : *arr) l.values.push_back(r.number(e, section + name, f));
    return l;
}

}  // namespace snake::toml_reading
