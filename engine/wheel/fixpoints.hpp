// Fixpoints of the isolated wheel: omega = 0, x = cos(phi), and sin(phi) = 0 or
// tanh(a x) = x. Their eigenvalues and type.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "engine/wheel/model.hpp"

#include <string>
#include <vector>

namespace snake::wheel {

enum class FixType { stable_node, stable_focus, saddle, saddle_focus, unstable_node, unstable_focus, nonhyperbolic };
const char* to_string(FixType t);

struct Fixpoint {
    State s;                         ///< (x, phi, 0), phi in (-pi, pi]
    Eigen::Vector3cd eigenvalues;    ///< sorted by real part, largest first
    FixType type;
    int unstable_dim;                ///< eigenvalues with positive real part
    bool stable() const { return unstable_dim == 0 && type != FixType::nonhyperbolic; }
};

/// The positive root x* of tanh(a x) = x (0 for a <= 1: the pitchfork at a_c = 1).
double self_consistent_x(double a);

/// Eigenvalues and type of the point s (a fixpoint).
Fixpoint classify(const Params& p, const State& s);

/// All fixpoints with phi in (-pi, pi], sorted by phi.
std::vector<Fixpoint> fixpoints(const Params& p);

/// Unit eigenvector of the real eigenvalue with the largest real part (the unstable
/// direction of a saddle with a 1-D unstable manifold).
Eigen::Vector3d unstable_direction(const Params& p, const State& s);

}  // namespace snake::wheel
