// The checks of a study that changes k or a while the train runs (k_c, continuation): its
// options' own rules, no per-car list of k or a (the study sets one value for every wheel),
// and every case a valid spec as the study runs it.
//
// Errors: check_study throws InvalidSpec ("WHO: ...") for the first problem found.
#pragma once

#include "engine/robot_spec.hpp"
#include "engine/simulation.hpp"

#include <string>
#include <vector>

namespace snake {

/// `options.validate()` first, then each case: a car_k or car_a list is refused with
/// `per_car_why`, and `as_run(case)` must validate.
template <class Options, class AsRun>
void check_study(const std::string& who, const Options& options, const std::vector<SimSpec>& cases,
                 const std::string& per_car_why, AsRun as_run) {
    if (const auto errors = options.validate(); !errors.empty()) throw InvalidSpec(who + ": " + errors.front().text());
    for (const SimSpec& s : cases) {
        for (const CarList& l : s.per_car)
            if (l.field == "k" || l.field == "a")
                throw InvalidSpec(who + ": car_" + l.field + " is not allowed (" + per_car_why + ")");
        const auto errors = as_run(s).validate();
        if (!errors.empty()) throw InvalidSpec(who + ": " + errors.front().text());
    }
}

}  // namespace snake
