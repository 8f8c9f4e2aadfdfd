// The Bullet robot as a TwinSystem (classify/model_tests/twin_system.hpp): a reference Simulation and a
// twin of the same spec, moved apart through exact state restores (engine/simulation_state.hpp).
//
// Tangent coordinates and norm: per dynamic body (car bodies, wheels, boxes)
//   position / L, rotation vector (rad), velocity * (1 s) / L, angular velocity * (1 s),
// and per wheel its membrane potential x; the norm is the Euclidean one of these
// coordinates; L = car 0's wheel radius (m).
// Symmetries are factored out of the difference: on open ground (no walls, no boxes) a
// train shifted in the plane moves as the original, and on flat ground also one turned
// about the vertical. Such a shift or turn never grows or shrinks, but a turned heading makes
// the positions drift apart linearly (a slow ln(t)/t that a finite run reads as a positive
// exponent). So difference() first moves the twin rigidly (in the plane, about z) until its
// first car's planar position (and heading) coincide with the reference's, then subtracts. So a distance of 1e-8 is 1e-8 wheel radii, 1e-8 rad,
// 1e-8 radii per second or 1e-8 in x. A rotation displaces a body about its centre of mass;
// the twin's contact caches are the reference's at the moment it is placed.
// The observable for the cross-distance test is bounded on the attractor: every wheel's rate
// omega (rad/s) and potential x, and the train's planar velocity (m/s).
//
// Errors: the constructor throws InvalidSpec for a bad spec (as Simulation); a twin that
// diverges reports healthy() = false.
#pragma once

#include "classify/model_tests/twin_system.hpp"
#include "engine/simulation.hpp"

#include <memory>

namespace snake {

class RobotTwin : public TwinSystem {
public:
    /// The reference starts from the spec's start (t = 0), or from `start` (a state saved from a
    /// simulation of the same spec: the end of a run).
    explicit RobotTwin(const SimSpec& spec, const SimulationState* start = nullptr);

    int dimension() const override;
    double time() const override { return reference_.time(); }
    void advance_reference(double span) override { reference_.advance(span); }
    void advance_twin(double span) override { twin_.advance(span); }
    std::unique_ptr<Snapshot> snapshot() const override;
    void place_twin(const Snapshot& at, const std::vector<double>& d) override;
    std::vector<double> difference() const override;
    std::vector<double> observable(bool twin) const override;
    bool healthy() const override;
    std::string norm() const override;

    const Simulation& reference() const { return reference_; }

    /// Tangent coordinates of b minus a (the norm above).
    static std::vector<double> minus(const SimulationState& b, const SimulationState& a, double length);
    /// b moved rigidly so that its body 0 has a's planar position (translate) and heading (turn).
    static SimulationState aligned(const SimulationState& b, const SimulationState& a, bool translate, bool turn);
    /// a displaced by d.
    static SimulationState plus(const SimulationState& a, const std::vector<double>& d, double length);

private:
    Simulation reference_, twin_;
    double length_;  // m, L
    bool translate_, turn_;  // the symmetries factored out
};

}  // namespace snake
