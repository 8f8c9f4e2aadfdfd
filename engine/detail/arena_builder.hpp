// Builds the arena in a World: ground plane, walls, movable boxes, gravity.
//
// Slope: the ground is always z = 0; a grade g tilts gravity instead,
//   g_vec = gravity * (-sin(theta), 0, -cos(theta)),  theta = atan(g),
// so +x points uphill, the slope is infinite, and walls and boxes stand on it.
#pragma once

#include "engine/detail/bullet_world.hpp"
#include "engine/robot_spec.hpp"

#include <vector>

namespace snake {

struct Arena {
    btRigidBody* ground = nullptr;
    std::vector<btRigidBody*> walls;
    std::vector<btRigidBody*> boxes;
    btVector3 gravity;     ///< m/s^2, in the ground frame
    btVector3 uphill;      ///< unit vector up the slope (+x)
};

Arena build_arena(World& world, const ArenaSpec& spec);

/// Gives the train's collision objects the contact properties the arena expects: their
/// contacts with the ground take the ground's softness undiluted (damping not added to).
void prepare_for_soft_ground(btRigidBody* part);

}  // namespace snake
