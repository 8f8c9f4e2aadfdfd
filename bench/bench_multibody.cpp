// Cost comparison (not the engine): the 5-car train as ONE btMultiBody (reduced
// coordinates, Featherstone) instead of rigid bodies with constraints, with the same
// controller, springs, soft ground and solver iterations. The universal joint between cars is
// a yaw link (revolute about z, with its +-pi/4 limit) and the rear car (revolute about y).
// Reports simulated seconds per wall second and the mean wheel speed, for comparison with
// bench_engine. Usage: bench_multibody [--cars N] [--duration S] [--iterations N] [--k K] [--a A]
#include "engine/controller.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    int cars = 5, iterations = 20;
    double duration = 60, k = 2, a = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        if (key == "--cars") cars = std::atoi(argv[i + 1]);
        else if (key == "--duration") duration = std::atof(argv[i + 1]);
        else if (key == "--iterations") iterations = std::atoi(argv[i + 1]);
        else if (key == "--k") k = std::atof(argv[i + 1]);
        else if (key == "--a") a = std::atof(argv[i + 1]);
    }
    const double R = 0.04, rb = 0.08, hb = 0.06, mb = 1.0, mw = 0.1, ww = 0.01, dt = 0.001, half = 1.1 * rb;
    const double sink = 0.5 * (mb + 2 * mw) * 9.8 / 2000.0;
    btSetCustomEnterProfileZoneFunc([](const char*) {});
    btSetCustomLeaveProfileZoneFunc([] {});

    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    btDbvtBroadphase broadphase;
    btMultiBodyConstraintSolver solver;
    btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
    world.setGravity(btVector3(0, 0, -9.8));
    world.getSolverInfo().m_numIterations = iterations;
    world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

    btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
    btRigidBody::btRigidBodyConstructionInfo gi(0, nullptr, &plane);
    btRigidBody ground(gi);
    ground.setFriction(0.64);
    ground.setContactStiffnessAndDamping(2000, 25);
    world.addRigidBody(&ground, 1, 2);

    const btVector3 body_I(mb * (3 * rb * rb + hb * hb) / 12, mb * (3 * rb * rb + hb * hb) / 12, 0.5 * mb * rb * rb);
    const btVector3 wheel_I(mw * (3 * R * R + ww * ww) / 12, 0.5 * mw * R * R, mw * (3 * R * R + ww * ww) / 12);
    const btVector3 yaw_I(1e-5, 1e-5, 1e-5);
    // links: car 0: wheels 0, 1; car c >= 1: yaw, body, wheel, wheel
    const int links = 2 + 4 * (cars - 1);
    btMultiBody body(links, mb, body_I, false, false);
    body.setBasePos(btVector3(0, 0, R - sink));
    body.setWorldToBaseRot(btQuaternion::getIdentity());
    body.setHasSelfCollision(false);
    body.setLinearDamping(0);
    body.setAngularDamping(0);
    std::vector<int> wheel_links, yaw_links, pitch_links;
    int next = 0, parent_body = -1;
    const btQuaternion id = btQuaternion::getIdentity();
    for (int c = 0; c < cars; ++c) {
        if (c > 0) {
            const int yaw = next++, pitch = next++;
            body.setupRevolute(yaw, 0.01, yaw_I, parent_body, id, btVector3(0, 0, 1), btVector3(-half, 0, 0), btVector3(0, 0, 0), true);
            body.setupRevolute(pitch, mb, body_I, yaw, id, btVector3(0, 1, 0), btVector3(0, 0, 0), btVector3(-half, 0, 0), true);
            yaw_links.push_back(yaw);
            pitch_links.push_back(pitch);
            parent_body = pitch;
        }
        for (double side : {1.0, -1.0}) {
            const int w = next++;
            body.setupRevolute(w, mw, wheel_I, parent_body, id, btVector3(0, 1, 0), btVector3(0, side * (rb + ww / 2), 0),
                               btVector3(0, 0, 0), true);
            wheel_links.push_back(w);
        }
    }
    body.finalizeMultiDof();
    world.addMultiBody(&body);

    btCylinderShapeZ body_shape(btVector3(rb, rb, hb / 2));
    body_shape.setMargin(0.001);
    btCylinderShape wheel_shape(btVector3(R, ww / 2, R));
    wheel_shape.setMargin(0.001);
    btSphereShape tiny(0.001);
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
    btAlignedObjectArray<btQuaternion> sq;
    btAlignedObjectArray<btVector3> sm;
    body.forwardKinematics(sq, sm);
    auto add_collider = [&](int link, btCollisionShape* shape) {
        auto col = std::make_unique<btMultiBodyLinkCollider>(&body, link);
        col->setCollisionShape(shape);
        col->setFriction(1.0);
        world.addCollisionObject(col.get(), 2, 1);
        if (link < 0) body.setBaseCollider(col.get());
        else body.getLink(link).m_collider = col.get();
        colliders.push_back(std::move(col));
    };
    add_collider(-1, &body_shape);
    for (int l = 0; l < links; ++l) {
        bool is_wheel = false, is_yaw = false;
        for (int w : wheel_links) is_wheel |= w == l;
        for (int y : yaw_links) is_yaw |= y == l;
        btCollisionShape* shape = &body_shape;
        if (is_wheel) shape = &wheel_shape;
        else if (is_yaw) shape = &tiny;
        add_collider(l, shape);
    }
    body.updateCollisionObjectWorldTransforms(sq, sm);
    std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
    for (int y : yaw_links) {
        limits.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(&body, y, -M_PI / 4, M_PI / 4));
        world.addMultiBodyConstraint(limits.back().get());
    }

    snake::NeuronParams np{a, 0.05, k, R, 0.002};
    const double decay = snake::membrane_decay(dt, 0.05);
    std::vector<double> x(wheel_links.size(), 0.0);
    const long long steps = std::llround(duration / dt);
    double sum_omega = 0;
    long long n_omega = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long long s = 0; s < steps; ++s) {
        for (std::size_t w = 0; w < wheel_links.size(); ++w) {
            const double phi = -M_PI / 3 + body.getJointPos(wheel_links[w]);
            const double omega = body.getJointVel(wheel_links[w]);
            x[w] = snake::advance_membrane(x[w], phi, decay);
            body.addJointTorque(wheel_links[w], snake::wheel_torque(np, x[w], phi, omega));
            if (s > steps / 2) {
                sum_omega += omega;
                ++n_omega;
            }
        }
        for (int l : yaw_links) body.addJointTorque(l, -1.0 * body.getJointPos(l) - 0.005 * body.getJointVel(l));
        for (int l : pitch_links) body.addJointTorque(l, -1.0 * body.getJointPos(l) - 0.005 * body.getJointVel(l));
        world.stepSimulation(dt, 0, dt);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("btMultiBody, %d cars, %d iterations, dt = 1 ms: %.1f simulated s per wall s; mean omega (2nd half) %.3f rad/s; "
                "base at (%.2f, %.2f, %.3f)\n",
                cars, iterations, duration / wall, sum_omega / std::max<long long>(1, n_omega), body.getBasePos().x(),
                body.getBasePos().y(), body.getBasePos().z());
    for (auto& l : limits) world.removeMultiBodyConstraint(l.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    world.removeMultiBody(&body);
    world.removeRigidBody(&ground);
    return 0;
}
