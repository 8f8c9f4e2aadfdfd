// Number formatting, once for the project.
//   exact(v):  the shortest text that reads back as the same double ("0.1", "1", "2.5e-07");
//              for anything that is read again: command lines, attributes, config hashes.
//   hex16(h):  a 64-bit hash as 16 hex digits.
//   json_counts(v): counts by name as a JSON object.
//   json_string(s): s as a quoted JSON string (quotes, backslashes and control characters escaped:
//              \n, \t, \r by name, the others as \u00XX).
#pragma once

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace snake {

inline std::string exact(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

inline std::string hex16(std::uint64_t h) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

inline std::string json_string(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            q += '\\';
            q += c;
        } else if (c == '\n') {
            q += "\\n";
        } else if (c == '\t') {
            q += "\\t";
        } else if (c == '\r') {
            q += "\\r";
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            q += buf;
        } else {
            q += c;
        }
    }
    return q + "\"";
}

/// Counts by name as a JSON object: {"a": 1, "b": 2}.
inline std::string json_counts(const std::vector<std::pair<std::string, std::size_t>>& counts) {
    std::string s = "{";
    for (const auto& [name, n] : counts) s += (s.size() > 1 ? ", " : "") + json_string(name) + ": " + std::to_string(n);
    return s + "}";
}

}  // namespace snake
