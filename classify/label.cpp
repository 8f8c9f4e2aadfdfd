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

}  // namespace

const char* to_string(Label label) {
    for (const auto& [l, word] : kSpellings)
        if (l == label) return word;
    return "undetermined";
}

bool label_from_string(const std::string& word, Label& label) {
    for (const auto& [l, w] : kSpellings)
        if (word == w) {
            label = l;
            return true;
        }
    return false;
}

const char* to_string(RobotLabel label) {
    for (const auto& [l, word] : kRobotSpellings)
        if (l == label) return word;
    return "error";
}

bool robot_label_from_string(const std::string& word, RobotLabel& label) {
    for (const auto& [l, w] : kRobotSpellings)
        if (word == w) {
            label = l;
            return true;
        }
    return false;
}

}  // namespace snake::cls
