// The recording stage on hand-made observations: sampling cadence, heading unwrapping,
// statistics over t >= transient, and the health verdicts.
#include "engine/detail/recorder.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using snake::detail::Observation;
using snake::detail::Recorder;

TEST_CASE("the recorder unwraps headings and averages only after the transient", "[engine][recorder]") {
    snake::NumericsSpec n;
    n.dt = 0.001;
    n.record_rate = 100;
    n.transient = 0.5;
    Recorder rec(n, 0.0, btVector3(1, 0, 0), 2, 1, 1000);
    CHECK(rec.every() == 10);
    Observation o;
    o.omega.assign(2, 0);
    o.phi.assign(2, 0);
    o.x.assign(2, 0);
    o.joint_yaw.assign(1, 0);
    o.joint_pitch.assign(1, 0);
    for (int i = 0; i <= 100; ++i) {
        o.t = i * 0.01;
        // the head turns at 10 rad/s: its wrapped heading jumps from +pi to -pi several times
        o.head_heading = std::remainder(10.0 * o.t, 2 * M_PI);
        o.tail_heading = 0;
        const double w = o.t < 0.5 ? 100.0 : (i % 2 ? 3.0 : -1.0);  // before vs after the transient
        o.omega = {w, w};
        o.com = btVector3(o.t, 0, 0);
        o.com_velocity = btVector3(2.0, 0, 0);
        rec.add(o);
    }
    // a stretch's statistics, asked during the run: the same arithmetic as the end's
    const snake::RunStats late = rec.stats(0.8, 0.9);
    CHECK(late.from == Approx(0.8));
    CHECK(late.window == Approx(0.1));
    CHECK(late.mean_abs_omega == Approx((6 * 1.0 + 5 * 3.0) / 11));  // t = 0.80 ... 0.90
    CHECK(rec.stats(2.0, 3.0).window == 0);  // no samples there
    CHECK(rec.stats(2.0, 3.0).from == 2.0);
    const snake::RunRecord r = rec.finish(0.5);
    REQUIRE(r.samples() == 101);
    CHECK(r.stats.from == Approx(0.5));
    CHECK(r.head_pose[4 * 100 + 3] == Approx(10.0).margin(1e-9));  // unwrapped: 10 rad after 1 s
    CHECK(r.stats.window == Approx(0.5));
    CHECK(r.stats.mean_abs_omega == Approx((26 * 1.0 + 25 * 3.0) / 51));  // t = 0.50 ... 1.00
    CHECK(r.stats.mean_v_forward == Approx(2.0));
    CHECK(r.stats.mean_v_slope == Approx(2.0));
    CHECK(r.stats.displacement == Approx(0.5));
}

TEST_CASE("health verdicts: non-finite, too far, too fast", "[engine][recorder]") {
    btSphereShape shape(0.1);
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, &shape, btVector3(1, 1, 1));
    btRigidBody b(info);
    const snake::detail::HealthLimits lim{btVector3(0, 0, 0), 10.0, 5.0};
    CHECK(snake::detail::health_problem(&b, "wheel", lim).empty());
    b.setLinearVelocity(btVector3(6, 0, 0));
    CHECK(snake::detail::health_problem(&b, "wheel", lim) == "a wheel exceeded max_speed");
    b.setLinearVelocity(btVector3(0, 0, 0));
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(11, 0, 0));
    b.setWorldTransform(t);
    CHECK(snake::detail::health_problem(&b, "box", lim) == "a box left the arena (max_distance)");
    b.setAngularVelocity(btVector3(NAN, 0, 0));
    CHECK(snake::detail::health_problem(&b, "car body", lim) == "non-finite state of a car body");
}
