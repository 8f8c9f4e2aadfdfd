// The one JSON writer of the project: every `--json`, the report's data and the evidence are
// built with it (numbers as format.hpp's exact(), NaN and infinities as null, booleans as
// true/false, strings escaped by json_string()).
//
//   JsonObject o;
//   o.add("label", "chaotic").add("lyapunov", 0.91).add("resolved", true)
//    .add("range", ok ? json_of(range) : Json::null());
//   std::string text = o.str();           // {"label": "chaotic", "lyapunov": 0.91, ...}
//
// A value is Json: made from a number, an integer, a bool, a string, a vector of them, an
// optional (null when empty), another JsonObject / JsonArray, or Json::raw(text) for text that
// is JSON already (a nested report).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "base/format.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace snake {

class JsonObject;
class JsonArray;

/// One JSON value as its text.
class Json {
public:
    Json(double v) : text_(json_number(v)) {}
    Json(float v) : text_(json_number(static_cast<double>(v))) {}
    Json(bool v) : text_(v ? "true" : "false") {}
    Json(int v) : text_(std::to_string(v)) {}
    Json(long v) : text_(std::to_string(v)) {}
    Json(long long v) : text_(std::to_string(v)) {}
    Json(unsigned v) : text_(std::to_string(v)) {}
    Json(unsigned long v) : text_(std::to_string(v)) {}
    Json(unsigned long long v) : text_(std::to_string(v)) {}
    Json(const std::string& s) : text_(json_string(s)) {}
    Json(const char* s) : text_(s ? json_string(s) : std::string("null")) {}
    Json(const JsonObject& o);
    Json(const JsonArray& a);
    template <class T>
    Json(const std::optional<T>& v) : text_(v ? Json(*v).str() : std::string("null")) {}
    template <class T>
    Json(const std::vector<T>& v);

    static Json null() { return raw("null"); }
    /// `v` to `digits` significant digits (a picture's coordinates), null where not finite.
    static Json rounded(double v, int digits) {
        if (!std::isfinite(v)) return null();
        return raw(strprintf("%.*g", digits, v));
    }
    /// Text that is JSON already (a nested report written by its own writer).
    static Json raw(std::string text) {
        Json j(0);
        j.text_ = std::move(text);
        return j;
    }
    const std::string& str() const { return text_; }

private:
    std::string text_;
};

/// `v` where `present`, else null: the "not computed" of a report.
template <class T>
Json json_if(bool present, const T& v) {
    return present ? Json(v) : Json::null();
}

/// {"key": value, ...} in the order added. `indent` > 0: one member per line, indented by it.
class JsonObject {
public:
    JsonObject& add(const std::string& key, const Json& value) {
        members_.emplace_back(key, value.str());
        return *this;
    }
    bool empty() const { return members_.empty(); }
    std::string str(int indent = 0) const {
        if (members_.empty()) return "{}";
        const std::string sep = indent > 0 ? ",\n" + std::string(static_cast<std::size_t>(indent), ' ') : ", ";
        std::string s = indent > 0 ? "{\n" + std::string(static_cast<std::size_t>(indent), ' ') : "{";
        for (std::size_t i = 0; i < members_.size(); ++i)
            s += (i ? sep : std::string()) + json_string(members_[i].first) + ": " + members_[i].second;
        return s + (indent > 0 ? "\n}" : "}");
    }

private:
    std::vector<std::pair<std::string, std::string>> members_;
};

/// [value, ...] in the order added. `indent` > 0: one element per line.
class JsonArray {
public:
    JsonArray& add(const Json& value) {
        items_.push_back(value.str());
        return *this;
    }
    bool empty() const { return items_.empty(); }
    std::size_t size() const { return items_.size(); }
    std::string str(int indent = 0) const {
        if (items_.empty()) return "[]";
        const std::string sep = indent > 0 ? ",\n" + std::string(static_cast<std::size_t>(indent), ' ') : ", ";
        std::string s = indent > 0 ? "[\n" + std::string(static_cast<std::size_t>(indent), ' ') : "[";
        for (std::size_t i = 0; i < items_.size(); ++i) s += (i ? sep : std::string()) + items_[i];
        return s + (indent > 0 ? "\n]" : "]");
    }

private:
    std::vector<std::string> items_;
};

inline Json::Json(const JsonObject& o) : text_(o.str()) {}
inline Json::Json(const JsonArray& a) : text_(a.str()) {}

template <class T>
Json::Json(const std::vector<T>& v) {
    JsonArray a;
    for (const T& x : v) a.add(Json(x));
    text_ = a.str();
}

}  // namespace snake
