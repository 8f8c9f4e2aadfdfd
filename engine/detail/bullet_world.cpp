#include "engine/detail/bullet_world.hpp"

#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include <cmath>

namespace snake::detail {

namespace {

/// Pairs inside the train whose bounding spheres are further apart than twice the contact
/// breaking threshold cannot touch and cannot hold a contact point (a point that far apart
/// would be dropped by the manifold's refresh): skip their narrowphase (convex-convex GJK),
/// which took about a fifth of a step although such contacts are rare. Pairs closer than
/// that get Bullet's default treatment, so a contact is found exactly as before.
/// A sphere about `centre` (shape frame) that holds the shape with its margin, m. For a
/// cylinder the tight one, sqrt(radius^2 + (height / 2)^2): Bullet's getBoundingSphere takes
/// the corners of the shape's box, too wide by a factor up to sqrt(2) (a car body's 0.119 m
/// for its 0.085 m), which let every wheel's pair with the next car's body through to GJK.
double bounding_radius(const btCollisionShape* shape, btVector3& centre) {
    if (shape->getShapeType() == CYLINDER_SHAPE_PROXYTYPE) {
        const auto* cylinder = static_cast<const btCylinderShape*>(shape);
        const btVector3 half = cylinder->getHalfExtentsWithMargin();  // the core plus its margin
        const int up = cylinder->getUpAxis();
        centre.setZero();
        const double radial = half[(up + 1) % 3], axial = half[up];
        return std::sqrt(radial * radial + axial * axial);
    }
    btScalar r;
    shape->getBoundingSphere(centre, r);
    return r;
}

void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher, const btDispatcherInfo& info) {
    const btBroadphaseProxy* p0 = pair.m_pProxy0;
    const btBroadphaseProxy* p1 = pair.m_pProxy1;
    if (p0->m_collisionFilterGroup == kGroupTrain && p1->m_collisionFilterGroup == kGroupTrain) {
        const auto* a = static_cast<const btCollisionObject*>(p0->m_clientObject);
        const auto* b = static_cast<const btCollisionObject*>(p1->m_clientObject);
        btVector3 ca, cb;
        const double ra = bounding_radius(a->getCollisionShape(), ca);
        const double rb = bounding_radius(b->getCollisionShape(), cb);
        const btVector3 d = a->getWorldTransform() * ca - b->getWorldTransform() * cb;
        const btScalar reach = ra + rb + 2 * gContactBreakingThreshold;
        if (d.length2() > reach * reach) {
            if (pair.m_algorithm) {
                btManifoldArray manifolds;
                pair.m_algorithm->getAllContactManifolds(manifolds);
                for (int i = 0; i < manifolds.size(); ++i) manifolds[i]->clearManifold();
            }
            return;
        }
    }
    btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

}  // namespace

btDefaultCollisionConstructionInfo World::pool_sizes() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = kPoolManifolds;
    info.m_defaultMaxCollisionAlgorithmPoolSize = kPoolAlgorithms;
    return info;
}

World::World() {
    plane_cylinder.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(CYLINDER_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, &cylinder_plane);
    dispatcher.registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE, &plane_cylinder);
    dispatcher.setNearCallback(near_callback);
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

}  // namespace snake::detail
