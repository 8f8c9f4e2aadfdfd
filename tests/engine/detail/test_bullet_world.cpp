// The world's dispatcher skips the narrowphase of train pairs that cannot touch
// (engine/detail/bullet_world.cpp), and only those: two train bodies drifting together still
// touch, with the contact point found when they meet, and lose it when they part.
#include "engine/detail/bullet_world.hpp"

#include <catch2/catch.hpp>

namespace {
int contacts(snake::World& w) {
    int n = 0;
    for (int i = 0; i < w.dispatcher.getNumManifolds(); ++i) n += w.dispatcher.getManifoldByIndexInternal(i)->getNumContacts();
    return n;
}
}  // namespace

TEST_CASE("train bodies far apart are skipped and train bodies that meet still touch", "[engine][contact]") {
    snake::World w;
    w.dynamics.setGravity(btVector3(0, 0, 0));
    auto* shape = w.make_shape<btCylinderShapeZ>(btVector3(0.08, 0.08, 0.03));
    shape->setMargin(0.001);
    const int train = snake::kGroupTrain;
    btRigidBody* a = w.add_body(shape, 1, btVector3(0.01, 0.01, 0.01), snake::yaw_pose(0, 0, 0, 0), train, train);
    btRigidBody* b = w.add_body(shape, 1, btVector3(0.01, 0.01, 0.01), snake::yaw_pose(0.5, 0, 0, 0), train, train);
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
