// One Bullet dynamics world with everything it owns. No globals, no sharing between
// simulations: each Simulation has its own World, so simulations run on any thread.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace snake {

/// Collision groups: the train never collides with itself (as in the original).
enum CollisionGroup : int {
    kGroupTrain = 1 << 6,
    kGroupStatic = 1 << 7,
    kGroupProps = 1 << 8,
};

/// User index that marks a wheel's collision object.
constexpr int kWheelTag = 0x5748;

/// Bullet's discrete world with one change: a wheel's persistent contact manifold with
/// the ground is cut to its single deepest point before the solver runs. Bullet keeps up
/// to four points per pair across steps; for a rolling wheel the older ones sit on the
/// rim behind the contact and, with a soft (ERP/CFM) ground, each carries part of the
/// load, which would multiply the ground's stiffness by the number of points and cost
/// solver rows. One point per wheel is what a rolling disc on a plane has.
class SnakeDynamicsWorld : public btDiscreteDynamicsWorld {
public:
    using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
    bool single_wheel_contact = true;

protected:
    void solveConstraints(btContactSolverInfo& info) override;
};

/// A pose on the ground frame: origin (x, y, z), rotated by `yaw` (rad) about +z.
btTransform yaw_pose(double x, double y, double z, double yaw);

struct World {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    SnakeDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &config};

    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    std::vector<std::unique_ptr<btTypedConstraint>> constraints;

    World() = default;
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

    /// Creates a body (mass 0: static) with the given principal inertia and adds it.
    btRigidBody* add_body(btCollisionShape* shape, double mass, const btVector3& inertia,
                          const btTransform& pose, int group, int mask);

    /// Adds a constraint; collisions between its two bodies are left to the groups.
    template <class C>
    C* add_constraint(std::unique_ptr<C> c) {
        C* raw = c.get();
        dynamics.addConstraint(raw, true);
        constraints.push_back(std::move(c));
        return raw;
    }
};

}  // namespace snake
