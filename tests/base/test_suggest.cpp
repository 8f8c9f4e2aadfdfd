// "Did you mean ...?" (base/suggest.hpp): the closest known word, and none for a word
// that is close to nothing.
#include "base/suggest.hpp"

#include <catch2/catch.hpp>

TEST_CASE("edit distance counts insertions, deletions, substitutions and neighbour swaps once each", "[base][suggest]") {
    CHECK(snake::edit_distance("duration", "duration") == 0);
    CHECK(snake::edit_distance("duraton", "duration") == 1);   // a letter left out
    CHECK(snake::edit_distance("durration", "duration") == 1); // one too many
    CHECK(snake::edit_distance("dutation", "duration") == 1);  // one wrong
    CHECK(snake::edit_distance("durtaion", "duration") == 1);  // two swapped
    CHECK(snake::edit_distance("", "abc") == 3);
}

TEST_CASE("the closest known word, or none when nothing is close", "[base][suggest]") {
    const std::vector<std::string> keys = {"cars", "k", "a", "tau", "duration", "transient", "dt", "record_rate"};
    CHECK(snake::closest("duraton", keys) == "duration");
    CHECK(snake::closest("transiet", keys) == "transient");
    CHECK(snake::closest("record-rate", keys) == "record_rate");
    CHECK(snake::closest("car", keys) == "cars");
    CHECK(snake::closest("xyz", keys).empty());          // three letters from everything
    CHECK(snake::closest("speed_of_light", keys).empty());
    CHECK(snake::did_you_mean("duraton", keys) == "did you mean 'duration'? ");
    CHECK(snake::did_you_mean("xyz", keys).empty());
}
