// A deterministic dynamical system run as a reference and a twin: the one interface under the
// model-based chaos tests (benettin.hpp: the largest Lyapunov exponent; cross_distance.hpp:
// the test of Wernecke, Sandor and Gros). The classifier knows nothing of what runs behind
// it: an ODE (reference_flows.hpp), a map, the isolated wheel, the Bullet robot
// (sweeps/studies/robot_twin.hpp).
//
// Errors: an implementation may throw from its constructor (a bad model); step() and the
// others report failure through healthy(), never by throwing.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace snake {

class TwinSystem {
public:
    /// A copy of the reference's whole state (opaque to the tests).
    struct Snapshot {
        virtual ~Snapshot() = default;
    };

    virtual ~TwinSystem() = default;

    /// Number of tangent coordinates of difference() and place_twin().
    virtual int dimension() const = 0;
    /// The reference's time (s; a map counts iterations).
    virtual double time() const = 0;
    /// Advances the reference (or the twin) by `span` (whole steps of the system).
    virtual void advance_reference(double span) = 0;
    virtual void advance_twin(double span) = 0;
    /// The reference's state now.
    virtual std::unique_ptr<Snapshot> snapshot() const = 0;
    /// Puts the twin at `at` displaced by d (tangent coordinates, in which the system's norm
    /// is the Euclidean one: |d| is the distance).
    virtual void place_twin(const Snapshot& at, const std::vector<double>& d) = 0;
    /// Twin minus reference in tangent coordinates: |difference()| is their distance.
    virtual std::vector<double> difference() const = 0;
    /// A bounded observable on the attractor (for the cross-distance test's distance and
    /// correlation), of the reference or of the twin.
    virtual std::vector<double> observable(bool twin) const = 0;
    /// false once reference or twin has failed (diverged).
    virtual bool healthy() const = 0;
    /// What the tangent coordinates and their norm are, in words (for reports).
    virtual std::string norm() const = 0;
};

/// A unit vector of dimension n, the same for the same seed (splitmix64, Box-Muller).
std::vector<double> random_direction(int n, unsigned long long seed);

/// Euclidean norm.
double norm2(const std::vector<double>& v);

}  // namespace snake
