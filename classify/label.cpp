#include "classify/label.hpp"

#include <array>
#include <utility>

namespace snake::cls {

namespace {

constexpr std::array<std::pair<Label, const char*>, 6> kSpellings = {{
    {Label::fixedpoint, "fixedpoint"},
    {Label::periodic, "periodic"},
    {Label::quasiperiodic, "quasiperiodic"},
    {Label::chaotic, "chaotic"},
    {Label::noise, "noise"},
    {Label::undetermined, "undetermined"},
}};

constexpr std::array<std::pair<RobotLabel, const char*>, 7> kRobotSpellings = {{
    {RobotLabel::stationary, "stationary"},
    {RobotLabel::oscillating, "oscillating"},
    {RobotLabel::straight, "straight"},
    {RobotLabel::meandering, "meandering"},
    {RobotLabel::chaotic, "chaotic"},
    {RobotLabel::diverged, "diverged"},
    {RobotLabel::error, "error"},
}};

template <class E, std::size_t N>
const char* spelling(const std::array<std::pair<E, const char*>, N>& table, E label) {
    for (const auto& [l, word] : table)
        if (l == label) return word;
    return table.back().second;  // unreachable for a valid enumerator
}

template <class E, std::size_t N>
bool parse(const std::array<std::pair<E, const char*>, N>& table, const std::string& word, E& label) {
    for (const auto& [l, w] : table)
        if (word == w) {
            label = l;
            return true;
        }
    return false;
}

}  // namespace

const char* to_string(Label label) { return spelling(kSpellings, label); }
bool label_from_string(const std::string& word, Label& label) { return parse(kSpellings, word, label); }
const char* to_string(RobotLabel label) { return spelling(kRobotSpellings, label); }
bool robot_label_from_string(const std::string& word, RobotLabel& label) { return parse(kRobotSpellings, word, label); }

}  // namespace snake::cls
