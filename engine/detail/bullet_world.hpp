// One Bullet dynamics world with everything it owns. No globals, no sharing between
// simulations: each Simulation has its own World, so simulations run on any thread.
#pragma once

#include "engine/detail/contact_model.hpp"

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace snake::detail {

/// Collision groups. As in the original, the train's parts collide with each other except
/// jointed pairs (a wheel and its car body, neighbouring car bodies): World::add_constraint
/// disables collisions between the two bodies of every constraint.
enum CollisionGroup : int {
    kGroupTrain = 1 << 6,
    kGroupStatic = 1 << 7,
    kGroupProps = 1 << 8,
};

/// A pose on the ground frame: origin (x, y, z), rotated by `yaw` (rad) about +z.
btTransform yaw_pose(double x, double y, double z, double yaw);

/// A dynamics world with the original's contact model (engine/detail/contact_model.hpp):
/// cylinders touch a plane at their rim edges, friction rows slip.
struct World {
    /// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms
    /// (7 MB, every page written when the world is made: about 20 ms for a process's first
    /// world, 0.4-1.8 ms per clone() after it). A train of N cars touches far fewer pairs (about 3N + the
    /// arena's objects); past the pool Bullet allocates each one on the heap (its dispatcher's
    /// fallback), so the pool's size changes the cost of making a world, not what is simulated.
    static constexpr int kPoolManifolds = 128;
    static constexpr int kPoolAlgorithms = 256;
    static btDefaultCollisionConstructionInfo pool_sizes();

    btDefaultCollisionConfiguration config{pool_sizes()};
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    SlipSolver solver;
    btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &config};
    CylinderPlaneAlgorithm::CreateFunc cylinder_plane, plane_cylinder;
    /// What every body added from now on is made of (contact_model.hpp): set it first.
    Substance substance;

    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    std::vector<std::unique_ptr<btTypedConstraint>> constraints;

    World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;
    ~World();

    template <class Shape, class... Args>
    Shape* make_shape(Args&&... args) {
        auto s = std::make_unique<Shape>(std::forward<Args>(args)...);
        Shape* raw = s.get();
        shapes.push_back(std::move(s));
        return raw;
    }

    /// Creates a body (mass 0: static) of the world's substance with the given principal
    /// inertia and adds it.
    btRigidBody* add_body(btCollisionShape* shape, double mass, const btVector3& inertia,
                          const btTransform& pose, int group, int mask);

    /// Adds a constraint; collisions between its two bodies are left to the groups. Its user
    /// constraint id is its index (the solver's order, canonical_order.hpp).
    template <class C>
    C* add_constraint(std::unique_ptr<C> c) {
        C* raw = c.get();
        raw->setUserConstraintId(static_cast<int>(constraints.size()));
        dynamics.addConstraint(raw, true);
        constraints.push_back(std::move(c));
        return raw;
    }
};

}  // namespace snake::detail
