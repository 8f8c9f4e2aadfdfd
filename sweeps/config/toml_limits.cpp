#include "sweeps/config/toml_limits.hpp"

#include <cctype>

namespace snake {

namespace {

bool bare_key_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+';
}

}  // namespace

TomlLimitProblem toml_limit_problem(const std::string& text) {
    if (text.size() > kMaxConfigBytes)
        return {1, "the config is " + std::to_string(text.size()) + " bytes, more than the " +
                       std::to_string(kMaxConfigBytes >> 20) + " MiB a config may have"};
    int line = 1;
    std::size_t parts = 1, run = 0;  // parts of the current dotted chain; length of the bare run
    bool in_chain = false;
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n; ++i) {
        const char c = text[i];
        if (c == '\n') ++line;
        if (c == '#') {  // a comment: to the end of the line
            while (i + 1 < n && text[i + 1] != '\n') ++i;
            in_chain = false;
            run = 0;
            continue;
        }
        if (c == '"' || c == '\'') {  // a string, possibly multi-line; a part of a chain too
            const bool multi = i + 2 < n && text[i + 1] == c && text[i + 2] == c;
            const std::string close = multi ? std::string(3, c) : std::string(1, c);
            std::size_t j = i + close.size();
            while (j < n && text.compare(j, close.size(), close) != 0) {
                if (text[j] == '\\' && c == '"') ++j;
                else if (text[j] == '\n') {
                    ++line;
                    if (!multi) break;  // an unterminated string: the parser says so
                }
                ++j;
            }
            i = j < n ? j + close.size() - 1 : n;
            if (!in_chain) parts = 1;
            in_chain = true;
            run = 0;
            continue;
        }
        if (bare_key_char(c)) {
            if (++run > kMaxKeyLength)
                return {line, "a key or value of more than " + std::to_string(kMaxKeyLength) + " characters"};
            if (!in_chain) parts = 1;
            in_chain = true;
            continue;
        }
        run = 0;
        if (c == '.' && in_chain) {
            if (++parts > kMaxKeyParts)
                return {line, "a dotted key of more than " + std::to_string(kMaxKeyParts) + " parts"};
            continue;
        }
        if (c == ' ' || c == '\t') continue;  // "a . b" is one key; spaces do not end a chain
        in_chain = false;
    }
    return {};
}

}  // namespace snake
