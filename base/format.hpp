// Number formatting, once for the project.
//   exact(v):  the shortest text that reads back as the same double ("0.1", "1", "2.5e-07");
//              for anything that is read again: command lines, attributes, config hashes.
//   strprintf(fmt, ...): printf into a std::string.
//   json_number(v): exact(v), or null where v is not finite (JSON has no NaN or Inf).
//   hex16(h):  a 64-bit hash as 16 hex digits.
//   json_counts(v): counts by name as a JSON object.
//   json_string(s): s as a quoted JSON string (quotes, backslashes and control characters escaped:
//              \n, \t, \r by name, the others as \u00XX; bytes that are not UTF-8 as U+FFFD:
//              always valid JSON, whatever the bytes of a file's name or header).
//   terminal_text(s): s safe to print on a terminal: control characters (ESC, BEL, C1, DEL)
//              and bytes that are not UTF-8 as \xNN; newlines and tabs kept if `keep_lines`.
//   excerpt(s): at most 80 characters of untrusted text, terminal-safe, for an error message
//              ("... (209715200 bytes)" after a cut).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <charconv>
#include <cstdarg>
#include <cmath>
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

/// printf into a std::string (any length).
inline std::string strprintf(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
inline std::string strprintf(const char* fmt, ...) {
    va_list args, again;
    va_start(args, fmt);
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, fmt, args);
    va_end(args);
    std::string s(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
    if (n > 0) std::vsnprintf(s.data(), s.size() + 1, fmt, again);
    va_end(again);
    return s;
}

/// A number for JSON: exact(v), or null for NaN and infinities (JSON has neither).
inline std::string json_number(double v) { return std::isfinite(v) ? exact(v) : std::string("null"); }

inline std::string hex16(std::uint64_t h) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

/// The length of the UTF-8 sequence at s[i] (1-4), or 0 if the bytes there are not one
/// (overlong forms, surrogates and code points above U+10FFFF are not).
inline std::size_t utf8_length(const std::string& s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = b(i);
    if (c < 0x80) return 1;
    std::size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((b(i + k) & 0xC0) != 0x80) return 0;
    if (c == 0xE0 && b(i + 1) < 0xA0) return 0;  // overlong
    if (c == 0xED && b(i + 1) >= 0xA0) return 0;  // a surrogate
    if (c == 0xF0 && b(i + 1) < 0x90) return 0;  // overlong
    if (c == 0xF4 && b(i + 1) >= 0x90) return 0;  // above U+10FFFF
    return n;
}

inline std::string json_string(const std::string& s) {
    std::string q = "\"";
    for (std::size_t i = 0; i < s.size();) {
        const char c = s[i];
        const std::size_t n = utf8_length(s, i);
        if (n == 0) {
            q += "\\ufffd";  // not UTF-8: the replacement character
            ++i;
            continue;
        }
        if (n > 1) {
            q.append(s, i, n);
            i += n;
            continue;
        }
        ++i;
        if (c == '"' || c == '\\') {
            q += '\\';
            q += c;
        } else if (c == '\n') {
            q += "\\n";
        } else if (c == '\t') {
            q += "\\t";
        } else if (c == '\r') {
            q += "\\r";
        } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            q += buf;
        } else {
            q += c;
        }
    }
    return q + "\"";
}

inline std::string terminal_text(const std::string& s, bool keep_lines = false) {
    std::string out;
    const auto hex = [&](unsigned char c) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
        out += buf;
    };
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const std::size_t n = utf8_length(s, i);
        if (n == 0) {
            hex(c);
            ++i;
        } else if (n == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) < 0xA0) {  // C1 controls
            hex(c);
            hex(static_cast<unsigned char>(s[i + 1]));
            i += 2;
        } else if (n == 1 && (c < 0x20 || c == 0x7f) && !(keep_lines && (c == '\n' || c == '\t'))) {
            hex(c);
            ++i;
        } else {
            out.append(s, i, n);
            i += n;
        }
    }
    return out;
}

inline std::string excerpt(const std::string& s, std::size_t max_chars = 80) {
    if (s.size() <= max_chars) return terminal_text(s);
    std::size_t cut = max_chars;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
    return terminal_text(s.substr(0, cut)) + "... (" + std::to_string(s.size()) + " bytes)";
}

/// Counts by name as a JSON object: {"a": 1, "b": 2}.
inline std::string json_counts(const std::vector<std::pair<std::string, std::size_t>>& counts) {
    std::string s = "{";
    for (const auto& [name, n] : counts) s += (s.size() > 1 ? ", " : "") + json_string(name) + ": " + std::to_string(n);
    return s + "}";
}

}  // namespace snake
