// The car-car joint as built (engine/detail/train_builder.cpp) against ODE's joint softness:
// a row held by a constant load settles where ODE's rows settle, at the error e that its
// correction erp e / dt balances against its compliance cfm f, e = dt cfm f / erp.
#include "engine/detail/bullet_world.hpp"
#include "engine/detail/train_builder.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

struct Pair {
    snake::detail::World world;
    snake::detail::Train train;
    explicit Pair(const snake::SimSpec& spec) {
        world.dynamics.setGravity(btVector3(0, 0, 0));  // the two cars float: only the joint acts
        world.dynamics.getSolverInfo().m_numIterations = 50;
        train = snake::detail::build_train(world, spec, 0, 0, 0);
    }
    // Equal and opposite loads on the two car bodies for n steps of dt.
    void load(const btVector3& torque, const btVector3& force, int n, double dt) {
        btRigidBody* a = train.bodies[0];
        btRigidBody* b = train.bodies[1];
        for (int i = 0; i < n; ++i) {
            a->applyTorque(-torque);
            b->applyTorque(torque);
            a->applyCentralForce(-force);
            b->applyCentralForce(force);
            world.dynamics.stepSimulation(dt, 0, dt);
        }
    }
    double yaw() const {
        const btMatrix3x3 rel = train.bodies[0]->getWorldTransform().getBasis().transpose() *
                                train.bodies[1]->getWorldTransform().getBasis();
        return std::atan2(rel[1][0], rel[0][0]);
    }
    double gap_x() const {  // distance between the car centres along x, minus the built one
        return train.bodies[0]->getCenterOfMassPosition().x() - train.bodies[1]->getCenterOfMassPosition().x();
    }
};

snake::SimSpec two_cars(double cfm) {
    snake::SimSpec s;
    s.cars = 2;
    s.joint.yaw_limit = 0;  // the yaw stops closed: the yaw is a locked axis, held by its stop rows
    s.joint.cfm = cfm;
    return s;
}

}  // namespace

TEST_CASE("the car-car joint yields to a load as ODE's rows do: e = dt cfm f / erp", "[engine][joint]") {
    const snake::SimSpec s = two_cars(1e-4);
    const double dt = s.numerics.dt, erp = s.joint.erp, cfm = s.joint.cfm;
    SECTION("the yaw stop under a yaw torque") {
        const double tau = 0.5;  // N m
        Pair p(s);
        p.load(btVector3(0, 0, tau), btVector3(0, 0, 0), 2000, dt);
        const double expected = dt * cfm * tau / erp;  // rad, 1.7e-7
        INFO("yaw " << p.yaw() << " rad, ODE's " << expected);
        CHECK(p.yaw() == Approx(expected).epsilon(0.05));
    }
    SECTION("a locked linear axis under a pull") {
        const double f = 2.0;  // N, pulling the rear car backwards
        Pair p(s);
        const double built = p.gap_x();
        p.load(btVector3(0, 0, 0), btVector3(-f, 0, 0), 2000, dt);
        const double expected = dt * cfm * f / erp;  // m, 6.7e-7
        INFO("stretch " << p.gap_x() - built << " m, ODE's " << expected);
        CHECK(p.gap_x() - built == Approx(expected).epsilon(0.05));
    }
    SECTION("cfm = 0: rigid") {
        Pair p(two_cars(0));
        p.load(btVector3(0, 0, 0.5), btVector3(0, 0, 0), 2000, dt);
        CHECK(std::fabs(p.yaw()) < 1e-9);
    }
}
