// The contact model of the original (engine/detail/contact_model.hpp) against analytic
// values: a friction row with slip creeps at v = slip F; a cylinder touches a plane at the
// lowest point of each rim edge; two rim contacts resist a wheel's spin about the normal; the
// ground answers a drive torque in the step it is applied; warm-started friction and joint
// rows reach the exact steady state at one solver iteration; the inlined sweeps equal Bullet's.
#include "engine/detail/bullet_world.hpp"
#include "engine/detail/contact_model.hpp"
#include "engine/detail/train_builder.hpp"
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

using snake::detail::World;

namespace {

struct Bench {
    World w;
    btRigidBody* ground;
    explicit Bench(double slip, double mu = 0.64, int iterations = 50, double warm = 1.0) {
        btContactSolverInfo& info = w.dynamics.getSolverInfo();
        info.m_numIterations = iterations;
        info.m_warmstartingFactor = warm;
        w.solver.warm_start = warm;
        info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
        info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
        w.solver.slip = slip;
        w.substance = {mu, 2000, 25};
        w.dynamics.setGravity(btVector3(0, 0, -9.8));
        auto* plane = w.make_shape<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
        ground = w.add_body(plane, 0, btVector3(0, 0, 0), snake::detail::yaw_pose(0, 0, 0, 0), snake::detail::kGroupStatic,
                            snake::detail::kGroupTrain | snake::detail::kGroupProps);
    }
    btRigidBody* cylinder(btCylinderShape* shape, double mass, const btTransform& pose) {
        shape->setMargin(0.001);
        btVector3 inertia;
        shape->calculateLocalInertia(mass, inertia);
        return w.add_body(shape, mass, inertia, pose, snake::detail::kGroupTrain, snake::detail::kGroupStatic);
    }
    void step(int n) {
        for (int i = 0; i < n; ++i) w.dynamics.stepSimulation(0.001, 0, 0.001);
    }
    /// A 1 kg puck (a cylinder standing on its cap: four rim contacts), settled for `settle`
    /// steps, then pushed along +x by `force` (N) for `push` steps.
    btRigidBody* pushed_puck(double force, int settle, int push) {
        btRigidBody* puck = cylinder(w.make_shape<btCylinderShapeZ>(btVector3(0.05, 0.05, 0.02)), 1.0,
                                     snake::detail::yaw_pose(0, 0, 0.02, 0.3));
        step(settle);
        for (int i = 0; i < push; ++i) {
            puck->applyCentralForce(btVector3(force, 0, 0));
            step(1);
        }
        return puck;
    }
    int contacts() {
        int n = 0;
        for (int i = 0; i < w.dispatcher.getNumManifolds(); ++i) n += w.dispatcher.getManifoldByIndexInternal(i)->getNumContacts();
        return n;
    }
};

}  // namespace

TEST_CASE("a cylinder touches a plane at the lowest point of each rim edge", "[engine][contact]") {
    // a wheel: axis along y, radius 0.04, half width 0.005, centre 0.039 above the plane z = 0
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(1, 2, 0.039));
    btVector3 p[snake::detail::kMaxCylinderPoints];
    double d[snake::detail::kMaxCylinderPoints];
    REQUIRE(snake::detail::cylinder_plane_points(t, 1, 0.04, 0.005, btVector3(0, 0, 1), 0, p, d) == 5);
    for (int i = 2; i < 5; ++i) CHECK(d[i] > 0.03);  // the other rim points stand off the plane
    for (int i = 0; i < 2; ++i) {
        CHECK(p[i].x() == Approx(1));
        CHECK(p[i].z() == Approx(-0.001));
        CHECK(d[i] == Approx(-0.001));
    }
    CHECK(std::fabs(p[0].y() - p[1].y()) == Approx(0.01));  // the two rim edges, a wheel width apart
    // tilted by 0.1 rad about x: the lower rim edge is deeper
    t.setRotation(btQuaternion(btVector3(1, 0, 0), 0.1));
    snake::detail::cylinder_plane_points(t, 1, 0.04, 0.005, btVector3(0, 0, 1), 0, p, d);
    CHECK(std::fabs(d[0] - d[1]) == Approx(0.01 * std::sin(0.1)).epsilon(1e-9));
    // standing on a cap: the lower cap's rim touches at four points a quarter turn apart
    t.setRotation(btQuaternion(btVector3(1, 0, 0), M_PI / 2));
    snake::detail::cylinder_plane_points(t, 1, 0.04, 0.005, btVector3(0, 0, 1), 0, p, d);
    int touching = 0;
    for (int i = 0; i < 5; ++i)
        if (std::fabs(p[i].z() - (0.039 - 0.005)) < 1e-12) ++touching;
    CHECK(touching == 4);
}

TEST_CASE("every wheel of a train holds two ground contacts", "[engine][contact]") {
    snake::SimSpec s;
    s.cars = 3;
    s.car.k = 0;
    s.numerics.duration = 0.05;
    snake::Simulation sim(s);
    sim.advance(0.05);
    CHECK(sim.contact_points() == 3 * 2 * snake::detail::kRimContacts);
}

TEST_CASE("a friction row with slip creeps at v = slip F", "[engine][contact]") {
    // A puck (a cylinder standing on its cap: four rim contacts) pushed sideways by a force
    // F well below mu N: each contact creeps at v = slip F_i, all at the puck's speed, so
    // v = slip F / 4. Without slip it does not move.
    for (double slip : {0.02, 0.005}) {
        Bench b(slip, 2.0);
        const double F = 2.0;  // N, against mu N = 19.6 N
        btRigidBody* puck = b.pushed_puck(F, 200, 300);  // settled on the soft ground, then pushed
        INFO("slip " << slip);
        CHECK(b.contacts() == 4);
        CHECK(puck->getLinearVelocity().x() == Approx(slip * F / 4).epsilon(0.02));
        CHECK(std::fabs(puck->getLinearVelocity().y()) < 1e-3 * slip * F / 4);
    }
    Bench rigid(0.0, 2.0);
    btRigidBody* puck = rigid.pushed_puck(2.0, 200, 300);
    CHECK(std::fabs(puck->getLinearVelocity().x()) < 1e-4);
}

TEST_CASE("two rim contacts resist a wheel's spin about the normal", "[engine][contact]") {
    // A wheel on its rim spinning about the vertical at omega: its rim contacts, w apart,
    // slide at +-omega w / 2, so each pushes back slip^-1 omega w / 2 and the torque is
    // c omega with c = w^2 / (2 slip): omega decays with time constant I_z / c.
    const double slip = 0.02, w = 0.01, R = 0.04, m = 0.1;
    Bench b(slip);
    btRigidBody* wheel = b.cylinder(b.w.make_shape<btCylinderShape>(btVector3(R, w / 2, R)), m,
                                    snake::detail::yaw_pose(0, 0, R - 0.001 - m * 9.8 / 2 / 2000, 0));
    b.step(50);
    const double omega0 = 0.3;  // rad/s: the rim speed 1.5 mm/s asks 0.075 N of each contact, below mu N = 0.31 N
    wheel->setAngularVelocity(btVector3(0, 0, omega0));
    const double I = m * (3 * R * R + w * w) / 12, c = w * w / (2 * slip);
    const double tau = I / c;  // 16 ms
    b.step(10);
    const double omega = wheel->getAngularVelocity().z();
    // the implicit step decays by 1 / (1 + dt / tau) per step
    CHECK(omega == Approx(omega0 * std::pow(1.0 / (1.0 + 0.001 / tau), 10)).epsilon(0.05));
    CHECK(omega < 0.6 * omega0);
}

TEST_CASE("the ground answers a wheel's drive torque in the same step", "[engine][contact]") {
    // A wheel at rest on its rim, a torque tau about its axle for one step dt. As in ODE's LCP,
    // the friction impulse P of that step already sees the torque: the contact points creep at
    // v_c = v - omega R = -(slip / 2) P / dt (two rim contacts), with v = P / m and
    // omega = (tau dt - R P) / I, so P (1/m + R^2/I + slip / (2 dt)) = R tau dt / I. Bullet's own
    // friction rows leave this step's torques out (they answer one step late): P = 0, v = 0.
    const double slip = 0.02, w = 0.1, R = 0.04, m = 0.1, dt = 0.001;  // a wide wheel: it stands
    Bench b(slip);
    btRigidBody* wheel = b.cylinder(b.w.make_shape<btCylinderShape>(btVector3(R, w / 2, R)), m,
                                    snake::detail::yaw_pose(0, 0, R - 0.001 - m * 9.8 / 2 / 2000, 0));
    b.step(200);  // settled
    wheel->setLinearVelocity(btVector3(0, 0, 0));
    wheel->setAngularVelocity(btVector3(0, 0, 0));
    const double tau = 1e-3;  // N m; the friction force it asks is far below mu N
    wheel->applyTorque(btVector3(0, tau, 0));  // about the axle (+y): the wheel rolls along +x
    b.step(1);
    const double I = m * R * R / 2;
    const double P = R * tau * dt / I / (1 / m + R * R / I + slip / 2 / dt);
    const double v = wheel->getLinearVelocity().x(), omega = wheel->getAngularVelocity().y();
    INFO("v " << v << " m/s, omega " << omega << " rad/s, expected |v| " << P / m);
    CHECK(std::fabs(v) == Approx(P / m).epsilon(0.03));
    CHECK(v * omega > 0);                                                      // rolling, not spinning in place
    CHECK(std::fabs(omega) == Approx((tau * dt - R * P) / I).epsilon(0.03));
}

TEST_CASE("warm-started friction rows reach the steady creep at one iteration", "[engine][contact]") {
    // The creep test above at ONE Gauss-Seidel sweep per step: warm-started, each step starts
    // from the last step's friction impulses, so a steady push converges over the steps to the
    // exact v = slip F / 4. From zero (Bullet's treatment of friction rows), one sweep per step
    // leaves the four rows' coupling unsolved and the creep is far off.
    auto creep = [](double warm) {
        Bench b(0.02, 2.0, 1, warm);
        btRigidBody* puck = b.pushed_puck(2.0, 300, 600);
        CHECK(b.contacts() == 4);
        return puck->getLinearVelocity().x();
    };
    const double exact = 0.02 * 2.0 / 4;
    const double warm = creep(1.0), cold = creep(0.0);
    INFO("warm " << warm << " m/s, cold " << cold << " m/s, exact " << exact);
    CHECK(warm == Approx(exact).epsilon(0.005));
    CHECK(std::fabs(cold - exact) > 0.05 * exact);  // measured: 8 % slow
}

TEST_CASE("warm-started joint rows hold a cantilever at two iterations", "[engine][contact]") {
    // A 1 kg body on a 0.1 m arm, held at rest by a hinge whose axis lies along the arm (world-
    // axis rows, as the wheel hinges): the rows carry the weight (m g dt per step in the
    // vertical row) and its torque, coupled through the arm. From zero, two Gauss-Seidel sweeps
    // per step leave part of the load to the position correction: the arm tilts and the body
    // sags. Warm-started, each step starts from the last one's impulses and reaches the exact
    // load: no sag. The solver keeps the impulses by constraint (SlipSolver::joint_impulses:
    // 5 hinge rows of kJointRowValues numbers).
    auto hold = [](double warm, double& vertical) {
        Bench b(0.0, 0.64, 2, warm);
        auto* box = b.w.make_shape<btBoxShape>(btVector3(0.02, 0.02, 0.02));
        btVector3 inertia;
        box->calculateLocalInertia(1.0, inertia);
        btRigidBody* anchor = b.w.add_body(box, 0, btVector3(0, 0, 0), snake::detail::yaw_pose(0, 0, 1.0, 0),
                                           snake::detail::kGroupStatic, 0);
        btRigidBody* bob = b.w.add_body(box, 1.0, inertia, snake::detail::yaw_pose(0.1, 0, 1.0, 0), snake::detail::kGroupProps, 0);
        auto hinge = std::make_unique<btHingeConstraint>(*anchor, *bob, btVector3(0.05, 0, 0), btVector3(-0.05, 0, 0),
                                                         btVector3(1, 0, 0), btVector3(1, 0, 0));
        hinge->setUseFrameOffset(false);
        b.w.add_constraint(std::move(hinge));
        b.step(3000);
        REQUIRE(b.w.solver.joint_impulses.size() == 1);
        REQUIRE(b.w.solver.joint_impulses[0].size() == 5 * snake::detail::kJointRowValues);
        vertical = 0;
        for (std::size_t i = 0; i < b.w.solver.joint_impulses[0].size(); i += snake::detail::kJointRowValues)
            vertical = std::max(vertical, std::fabs(b.w.solver.joint_impulses[0][i]));
        return 1.0 - bob->getCenterOfMassPosition().z();  // m, sag
    };
    double warm_load = 0, cold_load = 0;
    const double warm_sag = hold(1.0, warm_load), cold_sag = hold(0.0, cold_load);
    INFO("sag warm " << warm_sag << " m, cold " << cold_sag << " m; vertical impulse warm " << warm_load
                     << ", cold " << cold_load << " N s");
    CHECK(warm_load == Approx(9.8 * 0.001).epsilon(1e-6));  // the row carries m g dt
    CHECK(std::fabs(warm_sag) < 1e-9);
    CHECK(cold_sag > 1e-5);
}

TEST_CASE("the inlined sweeps give the numbers of Bullet's own sweeps to the last bit", "[engine][contact]") {
    // A 3-car train on the soft, slipping ground, its wheels driven at different torques (it
    // turns, so the yaw stops engage) into a loose box: every kind of row (wheel hinges, the
    // car joints' soft rows and stops, contact normals, slipping friction on the ground and
    // on the box). Run once with SlipSolver's inlined row update and once with Bullet's own
    // sweep; every body's pose and velocity must agree in every bit.
    auto run = [](bool inline_rows, int& inlined_steps) {
        Bench b(0.02, 0.64, 10, 1.0);
        b.w.solver.inline_rows = inline_rows;
        snake::SimSpec spec;
        spec.cars = 3;
        const snake::detail::Train t = snake::detail::build_train(b.w, spec, 0, 0, 0);
        auto* box = b.w.make_shape<btBoxShape>(btVector3(0.05, 0.05, 0.05));
        btVector3 inertia;
        box->calculateLocalInertia(0.2, inertia);
        b.w.add_body(box, 0.2, inertia, snake::detail::yaw_pose(0.4, 0.02, 0.05, 0.3), snake::detail::kGroupProps,
                     snake::detail::kGroupStatic | snake::detail::kGroupTrain | snake::detail::kGroupProps);
        inlined_steps = 0;
        for (int i = 0; i < 3000; ++i) {
            for (std::size_t w = 0; w < t.wheels.size(); ++w) {
                const btMatrix3x3& basis = t.bodies[w / 2]->getWorldTransform().getBasis();
                const btVector3 axle(basis[0][1], basis[1][1], basis[2][1]);
                const double torque = (w % 2 ? 0.004 : 0.010) * (1 + 0.5 * std::sin(0.01 * i + w));  // N m
                t.wheels[w]->applyTorque(torque * axle);
                t.bodies[w / 2]->applyTorque(-torque * axle);
            }
            b.step(1);
            inlined_steps += b.w.solver.sweeps_inlined();
        }
        std::vector<double> state;
        for (int i = 0; i < b.w.dynamics.getNumCollisionObjects(); ++i) {
            const btRigidBody* body = btRigidBody::upcast(b.w.dynamics.getCollisionObjectArray()[i]);
            const btTransform& x = body->getWorldTransform();
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) state.push_back(x.getBasis()[r][c]);
            for (int a = 0; a < 3; ++a) {
                state.push_back(x.getOrigin()[a]);
                state.push_back(body->getLinearVelocity()[a]);
                state.push_back(body->getAngularVelocity()[a]);
            }
        }
        return std::make_pair(state, t.bodies[0]->getCenterOfMassPosition());
    };
    int inlined = 0, own = 0;
    const auto [fast, head] = run(true, inlined);
    const auto [reference, head_reference] = run(false, own);
    INFO("head at " << head.x() << ", " << head.y() << " m");
    CHECK(inlined == 3000);  // the inlined sweep applies to every step of this world
    CHECK(own == 0);
    CHECK(head.x() > 0.3);   // the train moved into the box and turned
    CHECK(std::fabs(head.y()) > 0.01);
    REQUIRE(fast.size() == reference.size());
    CHECK(std::memcmp(fast.data(), reference.data(), fast.size() * sizeof(double)) == 0);
}
