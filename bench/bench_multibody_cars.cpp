// Cost probe (not the engine) for the engine-speed issue's lever "one btMultiBody per car":
// every car is a btMultiBody (its body the base, its two wheels revolute links, so the wheel
// hinges are exact reduced coordinates and cost no solver rows), and consecutive cars are
// tied by a 4-row constraint between their bases (the universal joint's three linear rows
// and its roll lock). Everything else as the engine's defaults (engine/robot_spec.hpp): the
// controller, the joint springs as torques, the rim contacts (engine/detail/contact_model.hpp,
// two points per wheel), the soft contact, the slip on both friction rows (Bullet's friction
// CFM, the same regularization as the engine's SlipSolver), dt and the solver iterations.
// Not modelled, so the probe's step is if anything cheaper than a faithful one: the yaw stops,
// collisions inside the train, the joints' softness, the friction rows' torque term
// (docs/model.md). Prints simulated seconds per wall second, the solver rows per step and
// the mean wheel speed, for comparison with bench_engine on the same machine.
// Usage: bench_multibody_cars [--cars N] [--duration S] [--iterations N] [--k K] [--a A]
#include "engine/controller.hpp"
#include "engine/detail/arena_builder.hpp"
#include "engine/detail/contact_model.hpp"
#include "engine/detail/train_builder.hpp"
#include "engine/robot_spec.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

/// The universal joint between the bases of two cars (front A, rear B): the pivots coincide
/// (three linear rows) and the front's yaw axis z_A stays perpendicular to the rear's pitch
/// axis y_B (one angular row about n = z_A x y_B: the roll is locked).
class UniversalJoint : public btMultiBodyConstraint {
public:
    UniversalJoint(btMultiBody* a, btMultiBody* b, const btVector3& pivot_a, const btVector3& pivot_b)
        : btMultiBodyConstraint(a, b, -1, -1, 4, false, MULTIBODY_CONSTRAINT_FIXED), pivot_a_(pivot_a), pivot_b_(pivot_b) {
        m_data.resize(4);
        allocateJacobiansMultiDof();
    }
    void finalizeMultiDof() override { allocateJacobiansMultiDof(); }
    int getIslandIdA() const override { return m_bodyA->getBaseCollider()->getIslandTag(); }
    int getIslandIdB() const override { return m_bodyB->getBaseCollider()->getIslandTag(); }
    void debugDraw(btIDebugDraw*) override {}

    void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                              const btContactSolverInfo& info) override {
        const btVector3 pa = m_bodyA->localPosToWorld(-1, pivot_a_);
        const btVector3 pb = m_bodyB->localPosToWorld(-1, pivot_b_);
        const btMatrix3x3 ba = m_bodyA->localFrameToWorld(-1, btMatrix3x3::getIdentity());
        const btMatrix3x3 bb = m_bodyB->localFrameToWorld(-1, btMatrix3x3::getIdentity());
        const btVector3 za = ba.getColumn(2), yb = bb.getColumn(1);
        const btVector3 n = za.cross(yb).normalized();
        for (int i = 0; i < 4; ++i) {
            btMultiBodySolverConstraint& row = rows.expandNonInitializing();
            row.m_orgConstraint = this;
            row.m_orgDofIndex = i;
            row.m_relpos1CrossNormal.setValue(0, 0, 0);
            row.m_contactNormal1.setValue(0, 0, 0);
            row.m_relpos2CrossNormal.setValue(0, 0, 0);
            row.m_contactNormal2.setValue(0, 0, 0);
            row.m_angularComponentA.setValue(0, 0, 0);
            row.m_angularComponentB.setValue(0, 0, 0);
            row.m_solverBodyIdA = data.m_fixedBodyId;
            row.m_solverBodyIdB = data.m_fixedBodyId;
            btVector3 lin(0, 0, 0), ang(0, 0, 0);
            double error;
            if (i < 3) {
                lin[i] = 1;
                error = (pa - pb)[i];
            } else {
                ang = n;
                error = std::asin(std::max(-1.0, std::min(1.0, za.dot(yb))));  // the rear's roll against the front
            }
            fillMultiBodyConstraint(row, data, nullptr, nullptr, ang, lin, pa, pb, error, info, -m_maxAppliedImpulse,
                                    m_maxAppliedImpulse, i == 3);
        }
    }

private:
    btVector3 pivot_a_, pivot_b_;
};

}  // namespace

int main(int argc, char** argv) {
    snake::SimSpec spec;
    spec.cars = 5;
    double duration = 60;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        if (key == "--cars") spec.cars = std::atoi(argv[i + 1]);
        else if (key == "--duration") duration = std::atof(argv[i + 1]);
        else if (key == "--iterations") spec.numerics.solver_iterations = std::atoi(argv[i + 1]);
        else if (key == "--k") spec.car.k = std::atof(argv[i + 1]);
        else if (key == "--a") spec.controller.a = std::atof(argv[i + 1]);
    }
    const snake::CarSpec& c = spec.car;
    const snake::ArenaSpec& ar = spec.arena;
    const snake::JointSpec& js = spec.joint;
    const double dt = spec.numerics.dt;
    btSetCustomEnterProfileZoneFunc([](const char*) {});
    btSetCustomLeaveProfileZoneFunc([] {});

    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    snake::detail::CylinderPlaneAlgorithm::CreateFunc cylinder_plane, plane_cylinder;
    plane_cylinder.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(CYLINDER_SHAPE_PROXYTYPE, STATIC_PLANE_PROXYTYPE, &cylinder_plane);
    dispatcher.registerCollisionCreateFunc(STATIC_PLANE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE, &plane_cylinder);
    btDbvtBroadphase broadphase;
    btMultiBodyConstraintSolver solver;
    btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
    world.setGravity(btVector3(0, 0, -ar.gravity));
    btContactSolverInfo& info = world.getSolverInfo();
    info.m_numIterations = spec.numerics.solver_iterations;
    info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION |
                         SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
    info.m_linearSlop = ar.contact_layer;
    info.m_frictionCFM = ar.contact_slip;  // times 1/dt in the rows: the engine's slip / dt

    const snake::detail::Substance substance = snake::detail::substance_of(ar);
    btStaticPlaneShape plane(btVector3(0, 0, 1), 0);
    btRigidBody::btRigidBodyConstructionInfo gi(0, nullptr, &plane);
    btRigidBody ground(gi);
    snake::detail::give_substance(&ground, substance);
    world.addRigidBody(&ground, 1, 2);

    btCylinderShapeZ body_shape(btVector3(c.body_radius, c.body_radius, c.body_height / 2));
    body_shape.setMargin(0.001);
    btCylinderShape wheel_shape(btVector3(c.wheel_radius, c.wheel_width / 2, c.wheel_radius));
    wheel_shape.setMargin(0.001);
    // the engine's inertias (engine/detail/train_builder.hpp): body axis z, wheel axle y
    const snake::detail::CylinderInertia bi = snake::detail::solid_cylinder_inertia(c.body_mass, c.body_radius, c.body_height);
    const snake::detail::CylinderInertia wi = snake::detail::solid_cylinder_inertia(c.wheel_mass, c.wheel_radius, c.wheel_width);
    const btVector3 body_I(bi.transverse, bi.transverse, bi.axial), wheel_I(wi.transverse, wi.axial, wi.transverse);
    const double sink = 0.5 * (c.body_mass + 2 * c.wheel_mass) * ar.gravity / (2 * ar.contact_stiffness) + ar.contact_layer;
    const double spacing = 2.2 * c.body_radius, lateral = c.body_radius + c.wheel_width / 2;

    std::vector<std::unique_ptr<btMultiBody>> cars;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
    std::vector<std::unique_ptr<UniversalJoint>> joints;
    const btQuaternion id = btQuaternion::getIdentity();
    for (int i = 0; i < spec.cars; ++i) {
        auto mb = std::make_unique<btMultiBody>(2, c.body_mass, body_I, false, false);
        mb->setBasePos(btVector3(-i * spacing, 0, c.wheel_radius - sink));
        mb->setWorldToBaseRot(id);
        mb->setHasSelfCollision(false);
        mb->setLinearDamping(0);
        mb->setAngularDamping(0);
        mb->setUseGyroTerm(true);
        for (int side = 0; side < 2; ++side)
            mb->setupRevolute(side, c.wheel_mass, wheel_I, -1, id, btVector3(0, 1, 0),
                              btVector3(0, side == 0 ? lateral : -lateral, 0), btVector3(0, 0, 0), true);
        mb->finalizeMultiDof();
        world.addMultiBody(mb.get());
        btAlignedObjectArray<btQuaternion> sq;
        btAlignedObjectArray<btVector3> sm;
        mb->forwardKinematics(sq, sm);
        for (int link = -1; link < 2; ++link) {
            auto col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), link);
            col->setCollisionShape(link < 0 ? static_cast<btCollisionShape*>(&body_shape) : &wheel_shape);
            snake::detail::give_substance(col.get(), substance);
            world.addCollisionObject(col.get(), 2, 1);
            if (link < 0) mb->setBaseCollider(col.get());
            else mb->getLink(link).m_collider = col.get();
            colliders.push_back(std::move(col));
        }
        mb->updateCollisionObjectWorldTransforms(sq, sm);
        if (i > 0) {
            joints.push_back(std::make_unique<UniversalJoint>(cars.back().get(), mb.get(), btVector3(-spacing / 2, 0, 0),
                                                              btVector3(spacing / 2, 0, 0)));
            world.addMultiBodyConstraint(joints.back().get());
        }
        cars.push_back(std::move(mb));
    }

    const snake::ControllerSpec& cs = spec.controller;
    const snake::NeuronParams np{cs.a, cs.tau, c.k, c.wheel_radius, cs.wheel_friction};
    const double decay = snake::membrane_decay(dt, cs.tau);
    std::vector<double> x(2 * cars.size(), cs.x0);
    const long long steps = std::llround(duration / dt);
    double sum_omega = 0, max_roll = 0;
    long long n_omega = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (long long s = 0; s < steps; ++s) {
        for (std::size_t ci = 0; ci < cars.size(); ++ci) {
            btMultiBody& mb = *cars[ci];
            for (int side = 0; side < 2; ++side) {
                const double phi = cs.phi0 + mb.getJointPos(side);
                const double omega = mb.getJointVel(side);
                double& xm = x[2 * ci + static_cast<std::size_t>(side)];
                xm = snake::advance_membrane(xm, phi, decay);
                mb.addJointTorque(side, snake::wheel_torque(np, xm, phi, omega));
                if (s > steps / 2) {
                    sum_omega += std::fabs(omega);
                    ++n_omega;
                }
            }
        }
        for (std::size_t ci = 1; ci < cars.size(); ++ci) {  // the joint springs, as the engine's
            btMultiBody& a = *cars[ci - 1];
            btMultiBody& b = *cars[ci];
            const btMatrix3x3 ba = a.localFrameToWorld(-1, btMatrix3x3::getIdentity());
            const btMatrix3x3 bb = b.localFrameToWorld(-1, btMatrix3x3::getIdentity());
            const btVector3 yaw_axis = ba.getColumn(2), pitch_axis = bb.getColumn(1);
            const btVector3 f = ba.transpose() * bb.getColumn(0);
            const double yaw = std::atan2(f.y(), f.x()), pitch = std::atan2(-f.z(), std::hypot(f.x(), f.y()));
            const btVector3 wa = a.localDirToWorld(-1, a.getBaseOmega()), wb = b.localDirToWorld(-1, b.getBaseOmega());
            const btVector3 rel = wb - wa;
            const btVector3 torque = (-js.stiffness * yaw - js.damping * rel.dot(yaw_axis)) * yaw_axis +
                                     (-js.stiffness * pitch - js.damping * rel.dot(pitch_axis)) * pitch_axis;
            b.addBaseTorque(torque);
            a.addBaseTorque(-torque);
            max_roll = std::max(max_roll, std::fabs(yaw_axis.dot(pitch_axis)));
        }
        world.stepSimulation(dt, 0, dt);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const btVector3 head = cars.front()->getBasePos();
    std::printf("btMultiBody per car, %d cars, %d iterations, dt = %g ms: %.1f simulated s per wall s (%.1f us per step); "
                "mean |omega| (2nd half) %.3f rad/s; head at (%.2f, %.2f, %.3f); largest roll error %.2g rad; "
                "manifolds %d\n",
                spec.cars, spec.numerics.solver_iterations, dt * 1e3, duration / wall, wall / static_cast<double>(steps) * 1e6,
                sum_omega / static_cast<double>(std::max<long long>(1, n_omega)), head.x(), head.y(), head.z(), max_roll,
                dispatcher.getNumManifolds());
    for (auto& j : joints) world.removeMultiBodyConstraint(j.get());
    for (auto& col : colliders) world.removeCollisionObject(col.get());
    for (auto& mb : cars) world.removeMultiBody(mb.get());
    world.removeRigidBody(&ground);
    return 0;
}
