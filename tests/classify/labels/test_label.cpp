// The labels' one table of spellings (classify/labels/label.hpp): every label reads back as itself,
// the words are the files' and JSON's, and a word that is no label is refused.
#include "classify/labels/label.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using snake::cls::Label;

TEST_CASE("every label is spelled once and reads back as itself", "[classify][label]") {
    const Label all[] = {Label::fixedpoint, Label::periodic, Label::quasiperiodic,
                         Label::chaotic,    Label::noise,    Label::undetermined};
    const char* words[] = {"fixedpoint", "periodic", "quasiperiodic", "chaotic", "noise", "undetermined"};
    for (int i = 0; i < 6; ++i) {
        CHECK(std::string(snake::cls::to_string(all[i])) == words[i]);
        Label back = Label::undetermined;
        REQUIRE(snake::cls::label_from_string(words[i], back));
        CHECK(back == all[i]);
        std::ostringstream o;
        o << all[i];
        CHECK(o.str() == words[i]);
    }
    Label untouched = Label::noise;
    CHECK_FALSE(snake::cls::label_from_string("meandering", untouched));  // a robot's label, not a series'
    CHECK_FALSE(snake::cls::label_from_string("Chaotic", untouched));
    CHECK(untouched == Label::noise);
}

TEST_CASE("every robot label is spelled once and reads back as itself", "[classify][label]") {
    using snake::cls::RobotLabel;
    const RobotLabel all[] = {RobotLabel::stationary, RobotLabel::oscillating, RobotLabel::straight, RobotLabel::meandering,
                              RobotLabel::irregular,  RobotLabel::chaotic,     RobotLabel::diverged, RobotLabel::error};
    const char* words[] = {"stationary", "oscillating", "straight", "meandering", "irregular", "chaotic", "diverged", "error"};
    for (int i = 0; i < 8; ++i) {
        CHECK(std::string(snake::cls::to_string(all[i])) == words[i]);
        RobotLabel back = RobotLabel::error;
        REQUIRE(snake::cls::robot_label_from_string(words[i], back));
        CHECK(back == all[i]);
    }
    RobotLabel untouched = RobotLabel::straight;
    CHECK_FALSE(snake::cls::robot_label_from_string("periodic", untouched));  // a series' label, not a robot's
    CHECK(untouched == RobotLabel::straight);
}
