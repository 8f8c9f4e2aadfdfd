// Published autonomous chaotic flows, equations and parameters as their authors gave them: the
// benchmark of the classifier's exponent (bench/classify_flows.cpp, docs/validation/classify.md
// "Published flows"), whose reference exponents are computed from these equations by
// Benettin's method (benettin.hpp). Three-dimensional flows (Sprott's 1994 cases B-S, Lorenz,
// Roessler, Chen, Lu, Chua, Thomas, Halvorsen, Rabinovich-Fabrikant, ...) and four-dimensional
// hyperchaotic ones (Roessler 1979, Lorenz, Chen); each with the start its author used or
// one on its attractor's basin.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "classify/model_tests/reference_flows.hpp"

#include <string>
#include <vector>

namespace snake {

struct PublishedFlow {
    std::string name;          ///< e.g. "Sprott B", "Lorenz (10, 28, 8/3)"
    std::string source;        ///< author(s), year
    OdeTwin::Field field;
    std::vector<double> start;
    bool hyperchaotic = false; ///< two positive exponents (4-D)
    bool classic = false;      ///< Lorenz, Roessler, Chua, Thomas: held to 10 %
};

/// Every flow of the benchmark (at least 40), in a fixed order.
const std::vector<PublishedFlow>& published_flows();

}  // namespace snake
