// Mathematical constants and the gravity of a slope: header-only, no dependencies, for
// every library of the project.
//
// Errors: constants only.
#pragma once

#include <cmath>

namespace snake {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;

/// Gravity on a ground of grade g (= tan(angle)) whose uphill is +x, in the ground's frame:
/// (-G sin(atan g), 0, -G cos(atan g)), m/s^2.
struct SlopeGravity {
    double x, z;
};
inline SlopeGravity slope_gravity(double G, double grade) {
    const double theta = std::atan(grade);
    return {-G * std::sin(theta), -G * std::cos(theta)};
}

/// An angle wrapped to (-pi, pi].
inline double wrap_pi(double a) {
    a = std::fmod(a + kPi, kTwoPi);
    if (a <= 0) a += kTwoPi;
    return a - kPi;
}

}  // namespace snake
