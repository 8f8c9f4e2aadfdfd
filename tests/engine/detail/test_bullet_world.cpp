// The world's dispatcher skips the narrowphase of train pairs that cannot touch
// (engine/detail/bullet_world.cpp), and only those: two train bodies drifting together still
// touch, with the contact point found when they meet, and lose it when they part; a wheel and
// a car body are skipped by their tight bounding spheres until their gap nearly closes.
#include "engine/detail/bullet_world.hpp"

#include <catch2/catch.hpp>

namespace {
int contacts(snake::detail::World& w) {
    int n = 0;
    for (int i = 0; i < w.dispatcher.getNumManifolds(); ++i) n += w.dispatcher.getManifoldByIndexInternal(i)->getNumContacts();
    return n;
}
}  // namespace

TEST_CASE("train bodies far apart are skipped and train bodies that meet still touch", "[engine][contact]") {
    snake::detail::World w;
    w.dynamics.setGravity(btVector3(0, 0, 0));
    auto* shape = w.make_shape<btCylinderShapeZ>(btVector3(0.08, 0.08, 0.03));
    shape->setMargin(0.001);
    const int train = snake::detail::kGroupTrain;
    btRigidBody* a = w.add_body(shape, 1, btVector3(0.01, 0.01, 0.01), snake::detail::yaw_pose(0, 0, 0, 0), train, train);
    btRigidBody* b = w.add_body(shape, 1, btVector3(0.01, 0.01, 0.01), snake::detail::yaw_pose(0.5, 0, 0, 0), train, train);
    b->setLinearVelocity(btVector3(-0.5, 0, 0));  // 0.34 m apart: they meet after about 0.68 s
    double first_contact = -1;
    for (int i = 0; i < 1000 && first_contact < 0; ++i) {
        w.dynamics.stepSimulation(0.001, 0, 0.001);
        if (contacts(w) > 0) first_contact = 0.001 * (i + 1);
    }
    INFO("first contact at t = " << first_contact << " s");
    REQUIRE(first_contact > 0.6);
    CHECK(first_contact < 0.72);
    CHECK((b->getCenterOfMassPosition() - a->getCenterOfMassPosition()).length() < 0.17);
    // pulled apart again: the manifold is emptied once they are far apart
    a->setLinearVelocity(btVector3(-1, 0, 0));
    b->setLinearVelocity(btVector3(1, 0, 0));
    for (int i = 0; i < 300; ++i) w.dynamics.stepSimulation(0.001, 0, 0.001);
    CHECK(contacts(w) == 0);
}

TEST_CASE("a wheel meets a car body when their shapes touch, not before and not later", "[engine][contact]") {
    // A wheel (radius 0.04 m, width 0.01 m, axis y) moving along x onto a car body (radius
    // 0.08 m, height 0.06 m, axis z): the cull uses each cylinder's tight bounding sphere, and
    // the contact still appears when the gap closes (0.10 m at 0.5 m/s: after 0.2 s).
    snake::detail::World w;
    w.dynamics.setGravity(btVector3(0, 0, 0));
    auto* body_shape = w.make_shape<btCylinderShapeZ>(btVector3(0.08, 0.08, 0.03));
    auto* wheel_shape = w.make_shape<btCylinderShape>(btVector3(0.04, 0.005, 0.04));
    body_shape->setMargin(0.001);
    wheel_shape->setMargin(0.001);
    const int train = snake::detail::kGroupTrain;
    w.add_body(body_shape, 1, btVector3(0.01, 0.01, 0.01), snake::detail::yaw_pose(0, 0, 0, 0), train, train);
    btRigidBody* wheel = w.add_body(wheel_shape, 0.1, btVector3(1e-4, 1e-4, 1e-4), snake::detail::yaw_pose(0.22, 0, 0, 0),
                                    train, train);
    wheel->setLinearVelocity(btVector3(-0.5, 0, 0));
    double first_contact = -1;
    int manifolds_while_far = 0;
    for (int i = 0; i < 400 && first_contact < 0; ++i) {
        w.dynamics.stepSimulation(0.001, 0, 0.001);
        if (contacts(w) > 0) first_contact = 0.001 * (i + 1);
        const double gap = wheel->getCenterOfMassPosition().x() - 0.12;  // m, between the shapes
        if (gap > 0.05) manifolds_while_far += w.dispatcher.getNumManifolds();
    }
    INFO("first contact at t = " << first_contact << " s");
    CHECK(manifolds_while_far == 0);  // skipped while more than two breaking thresholds apart
    REQUIRE(first_contact > 0);
    // Bullet reports a point once the gap is below its contact breaking threshold (0.02 m)
    CHECK(first_contact > 0.2 - 0.02 / 0.5 - 0.003);
    CHECK(first_contact < 0.2 + 0.003);
}
