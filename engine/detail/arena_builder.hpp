// Builds the arena in a World: ground plane, ramps (more ground planes), walls, movable
// boxes, gravity.
//
// Slope: the ground is always z = 0; a grade g tilts gravity instead,
//   g_vec = gravity * (-sin(theta), 0, -cos(theta)),  theta = atan(g),
// so +x points uphill, the slope is infinite, and walls and boxes stand on it.
#pragma once

#include "engine/detail/bullet_world.hpp"
#include "engine/robot_spec.hpp"

#include <vector>

namespace snake::detail {

struct Arena {
    btRigidBody* ground = nullptr;
    std::vector<btRigidBody*> walls;
    std::vector<btRigidBody*> boxes;
    std::vector<btRigidBody*> ramps;
    btVector3 gravity;     ///< m/s^2, in the ground frame
    btVector3 uphill;      ///< unit vector up the slope (+x)
};

/// Builds the arena; its objects take the world's substance (World::substance).
Arena build_arena(World& world, const ArenaSpec& spec);

/// The one contact substance of the arena's spec (engine/detail/contact_model.hpp).
Substance substance_of(const ArenaSpec& spec);

}  // namespace snake::detail
