// Test helper: a spec of `cars` cars with rod constant k (N), run for `duration` seconds;
// everything else the reference model's defaults.
#pragma once

#include "engine/robot_spec.hpp"

namespace snake_test {

inline snake::SimSpec spec_for(double k, int cars, double duration) {
    snake::SimSpec s;
    s.cars = cars;
    s.car.k = k;
    s.numerics.duration = duration;
    return s;
}

}  // namespace snake_test
