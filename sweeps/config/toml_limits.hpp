// Limits checked on a config's text before the TOML library sees it: the library recurses
// once per part of a dotted key (a.a.a... 50,000 parts deep overflows its stack), and holds a
// whole file in memory. Nested arrays and inline tables the library caps itself (256).
//
// Errors: throws nothing: a text over a limit is the returned problem (config_toml.hpp turns
// it into a ConfigError with its line).
#pragma once

#include <cstddef>
#include <string>

namespace snake {

constexpr std::size_t kMaxConfigBytes = 16u << 20;  ///< a config file of at most 16 MiB
constexpr std::size_t kMaxKeyParts = 64;            ///< a dotted key (or table name) of at most 64 parts
constexpr std::size_t kMaxKeyLength = 1024;         ///< a bare key (or number) of at most 1024 characters

struct TomlLimitProblem {
    int line = 0;          ///< 1-based; 0: none
    std::string message;   ///< what is over which limit
};

/// The first place where `text` goes over a limit above, or {0, ""}. Strings and comments
/// are skipped as TOML reads them (basic, literal and multi-line strings).
TomlLimitProblem toml_limit_problem(const std::string& text);

}  // namespace snake
