#include "classify/label.hpp"

#include "engine/base/spelling.hpp"

namespace snake::cls {

namespace {

constexpr Spellings<Label, 6> kSpellings = {{
    {Label::fixedpoint, "fixedpoint"},
    {Label::periodic, "periodic"},
    {Label::quasiperiodic, "quasiperiodic"},
    {Label::chaotic, "chaotic"},
    {Label::noise, "noise"},
    {Label::undetermined, "undetermined"},
}};

constexpr Spellings<RobotLabel, 8> kRobotSpellings = {{
    {RobotLabel::stationary, "stationary"},
    {RobotLabel::oscillating, "oscillating"},
    {RobotLabel::straight, "straight"},
    {RobotLabel::meandering, "meandering"},
    {RobotLabel::irregular, "irregular"},
    {RobotLabel::chaotic, "chaotic"},
    {RobotLabel::diverged, "diverged"},
    {RobotLabel::error, "error"},
}};

}  // namespace

const char* to_string(Label label) { return spelling(kSpellings, label); }
bool label_from_string(const std::string& word, Label& label) { return parse_spelling(kSpellings, word, label); }
const char* to_string(RobotLabel label) { return spelling(kRobotSpellings, label); }
bool robot_label_from_string(const std::string& word, RobotLabel& label) { return parse_spelling(kRobotSpellings, word, label); }

}  // namespace snake::cls
