// One table of spellings per enumeration: a value's word and the value a word spells, for
// the types whose words are written to files and JSON (labels, verdicts).
//   spelling(table, value): the word of `value` (the table's last word for a value not in it).
//   parse_spelling(table, word, value): true and `value` set if `word` is in the table.
//
// Errors: throws nothing.
#pragma once

#include <array>
#include <string>
#include <utility>

namespace snake {

template <class E, std::size_t N>
using Spellings = std::array<std::pair<E, const char*>, N>;

template <class E, std::size_t N>
const char* spelling(const Spellings<E, N>& table, E value) {
    for (const auto& [v, word] : table)
        if (v == value) return word;
    return table.back().second;  // unreachable for a valid enumerator
}

template <class E, std::size_t N>
bool parse_spelling(const Spellings<E, N>& table, const std::string& word, E& value) {
    for (const auto& [v, w] : table)
        if (word == w) {
            value = v;
            return true;
        }
    return false;
}

}  // namespace snake
