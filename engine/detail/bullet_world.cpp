#include "engine/detail/bullet_world.hpp"

#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>

namespace snake {

World::World() {
    plane_cylinder.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(CYLINDER_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, &cylinder_plane);
    dispatcher.registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE, &plane_cylinder);
    // One solver call for the whole world (its order is canonical, contact_model.hpp 4.).
    dynamics.getSimulationIslandManager()->setSplitIslands(false);
}

btTransform yaw_pose(double x, double y, double z, double yaw) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(x, y, z));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
    return t;
}

World::~World() {
    // Bullet's world walks its objects on destruction: take them out first.
    for (auto it = constraints.rbegin(); it != constraints.rend(); ++it) dynamics.removeConstraint(it->get());
    for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) dynamics.removeRigidBody(it->get());
}

btRigidBody* World::add_body(btCollisionShape* shape, double mass, const btVector3& inertia,
                             const btTransform& pose, int group, int mask) {
    // No motion state: the body's world transform is the state (no interpolation copies).
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform = pose;
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    if (mass > 0) body->setActivationState(DISABLE_DEACTIVATION);
    btRigidBody* raw = body.get();
    give_substance(raw, substance);
    dynamics.addRigidBody(raw, group, mask);
    bodies.push_back(std::move(body));
    return raw;
}

}  // namespace snake
