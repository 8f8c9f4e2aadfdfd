// Bullet's contact manifolds of a world, saved and put back (engine/simulation_state.hpp).
//
// A manifold is named by its pair (the two collision objects' indices in the world) and its
// place in the list the pair's collision algorithm reports (a compound body has one manifold
// per child shape that overlaps the other object). Which pairs and manifolds exist after a
// collision detection depends only on the poses it ran at; so restore_contacts expects a
// world whose last collision detection ran at the poses the saved world's did (the state's
// collision poses), and then overwrites every manifold's points with the saved ones.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <vector>

namespace snake::detail {

struct ContactCache {
    struct Manifold {
        int object0 = -1, object1 = -1;  ///< world indices of the pair's two objects
        int ordinal = 0;                  ///< place in the pair's manifold list
        std::vector<btManifoldPoint> points;
    };
    std::vector<Manifold> manifolds;  ///< only those holding points
};

/// Every manifold holding points. Throws std::logic_error if the dispatcher holds a manifold
/// that no pair's algorithm reports (it could not be put back).
ContactCache save_contacts(btCollisionWorld& world);

/// Clears every manifold of `world` and fills those named in `cache` with its points. Throws
/// std::logic_error if a saved manifold has no counterpart (the collision poses differ).
void restore_contacts(btCollisionWorld& world, const ContactCache& cache);

}  // namespace snake::detail
