#include "classify/labels/label.hpp"

#include "base/json.hpp"
#include "base/spelling.hpp"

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

const std::vector<RobotLabelInfo>& robot_label_table() {
    // Lightness falls from stationary to diverged in steps of at least 9 (CIELAB L*), so that
    // the labels stay apart in greyscale; the hues keep them apart (CIELAB distance >= 20)
    // for normal vision and the three dichromacies (tests/classify/label_colours.py).
    static const std::vector<RobotLabelInfo> table = {
        {RobotLabel::stationary, "stationary", "#e8e8e8", "", "at rest: mean |omega| below still_omega"},
        {RobotLabel::oscillating, "oscillating", "#66aaee", "", "forth and back in place: |mean omega| small against mean |omega|"},
        {RobotLabel::straight, "straight", "#117733", "", "moving with every car's wheels in step: no lateral swing"},
        {RobotLabel::meandering, "meandering", "#cc6677", "", "moving with a regular lateral swing (spectral lines, 0-1 test K < 0.5)"},
        {RobotLabel::irregular, "irregular", "#ddcc77", "//",
         "moving, neither straight nor a regular swing; chaos not shown (no positive exponent resolved)"},
        {RobotLabel::chaotic, "chaotic", "#332288", "",
         "moving irregularly with a positive largest exponent shown (the model's twins or a resolved data exponent)"},
        {RobotLabel::diverged, "diverged", "#000000", "", "the run blew up physically (a speed or distance limit)"},
        {RobotLabel::error, "error", "#882255", "", "the run failed or its data cannot be labelled (the message says why)"},
    };
    return table;
}

std::string robot_label_table_json() {
    JsonArray a;
    for (const RobotLabelInfo& l : robot_label_table())
        a.add(JsonObject().add("name", l.name).add("colour", l.colour).add("hatch", l.hatch).add("meaning", l.meaning));
    return a.str(1);
}

}  // namespace snake::cls
