#include "engine/simulation.hpp"

#include "base/constants.hpp"
#include "base/fnv1a.hpp"
#include "base/format.hpp"
#include "engine/controller.hpp"
#include "engine/parameters.hpp"
#include "engine/detail/arena_builder.hpp"
#include "engine/detail/bullet_world.hpp"
#include "engine/detail/contact_cache.hpp"
#include "engine/detail/profile_hooks.hpp"
#include "engine/detail/recorder.hpp"
#include "engine/detail/train_builder.hpp"

#include <chrono>
#include <cstdint>
#include <cmath>
#include <sstream>

namespace snake {

using namespace detail;  // the engine's own internals (engine/detail/)

namespace {

// Deterministic replica perturbation of wheel w's start: splitmix64 of (seed, w) and a
// Box-Muller normal with std 1e-3 rad; 0 for seed 0.
double replica_shift(unsigned long long seed, std::size_t w) {
    if (seed == 0) return 0.0;
    auto mix = [](std::uint64_t z) {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    };
    const std::uint64_t a = mix(seed * 1000003ULL + 2 * w), b = mix(seed * 1000003ULL + 2 * w + 1);
    const double u1 = (static_cast<double>(a >> 11) + 1.0) / 9007199254740993.0;
    const double u2 = static_cast<double>(b >> 11) / 9007199254740992.0;
    return 1e-3 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
}

// One wheel's controller: its state (what save_state keeps, ControllerState), what is fixed for
// the run (the neuron's time constant, the wheel's radius and friction) and its bodies.
struct WheelState {
    ControllerState s;
    double tau = 0, radius = 0, friction = 0;
    btRigidBody* wheel = nullptr;
    btRigidBody* car = nullptr;
    NeuronParams params() const { return NeuronParams{s.a, tau, s.k, radius, friction}; }
    btVector3 axle() const { return btVector3(s.axle[0], s.axle[1], s.axle[2]); }
};

}  // namespace


struct Change {
    enum Kind { drive, slope, perturb, restore } kind;
    long long step;
    int wheel;
    double a, b;
    std::shared_ptr<const SimulationState> state = nullptr;  // restore
};

namespace {

void put(const btMatrix3x3& m, std::array<double, 9>& out) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(3 * r + c)] = m[r][c];
}
void put(const btVector3& v, std::array<double, 3>& out) {
    for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(k)] = v[k];
}
btVector3 vec(const std::array<double, 3>& a) { return btVector3(a[0], a[1], a[2]); }
btTransform pose(const std::array<double, 9>& b, const std::array<double, 3>& o) {
    return btTransform(btMatrix3x3(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8]), vec(o));
}

}  // namespace

struct Simulation::Impl {
    SimSpec spec;                 // as constructed; changes are in `changes`
    std::vector<Change> changes;
    World world;
    Arena arena;
    Train train;
    std::vector<WheelState> wheels;
    std::vector<btRigidBody*> train_parts;  // bodies + wheels, for COM
    std::vector<double> part_mass;
    double decay = 0;   // exp(-h/tau), h = controller period
    double h = 0;       // s, controller period
    long long step_count = 0;
    RunStatus status = RunStatus::ok;
    std::string message;
    double bullet_seconds = 0;
    btVector3 start_pos;
    double grade = 0;                        // the ground's grade now
    std::vector<btRigidBody*> dynamic;       // the bodies a state holds, world order
    std::vector<btTransform> collision_pose; // of `dynamic`, at the start of the last step
    std::uint64_t world_key = 0;

    explicit Impl(const SimSpec& s) : spec(s) {
        install_profile_hooks();  // Bullet's profiler off (engine/stage_profile.hpp)
        world.solver.setRandSeed(0);
        btContactSolverInfo& info = world.dynamics.getSolverInfo();
        info.m_numIterations = spec.numerics.solver_iterations;
        info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
        // Two friction rows per contact along fixed directions (ODE's friction pyramid with
        // dPlaneSpace axes), each with the force-dependent slip (contact_model.hpp).
        info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION;
        info.m_linearSlop = spec.arena.contact_layer;
        world.solver.slip = spec.arena.contact_slip;
        // Every row starts from its last step's impulse (contact_model.hpp, 6.).
        info.m_warmstartingFactor = spec.numerics.warm_start;
        world.solver.warm_start = spec.numerics.warm_start;

        world.substance = substance_of(spec.arena);  // every body of the world is made of it
        arena = build_arena(world, spec.arena);
        train = build_train(world, spec, 0.0, 0.0, spec.arena.heading);

        const ControllerSpec& c = spec.controller;
        h = spec.numerics.dt * spec.numerics.control_every;
        decay = membrane_decay(h, c.tau);
        const double phi0 = c.reverse ? -c.phi0 : c.phi0;
        for (size_t w = 0; w < train.wheels.size(); ++w) {
            WheelState ws;
            ws.s.a = c.a;
            ws.s.k = train.wheel_k[w];
            ws.tau = c.tau;
            ws.radius = train.wheel_radius[w];
            ws.friction = c.wheel_friction;
            ws.wheel = train.wheels[w];
            ws.car = train.bodies[w / 2];
            ws.s.phi = phi0 + replica_shift(spec.seed, w);
            ws.s.x = c.x0;
            wheels.push_back(ws);
        }
        for (btRigidBody* b : train.bodies) train_parts.push_back(b);
        for (btRigidBody* b : train.wheels) train_parts.push_back(b);
        for (btRigidBody* b : train_parts) part_mass.push_back(1.0 / b->getInvMass());
        start_pos = com_position();
        grade = spec.arena.slope;
        Fnv1a key;
        for (const auto& b : world.bodies) {
            const double mass = b->getInvMass() > 0 ? 1.0 / b->getInvMass() : 0.0;
            const btVector3 inertia = b->getLocalInertia();
            const int shape = b->getCollisionShape()->getShapeType();
            key.add(&mass, sizeof mass);
            key.add(&shape, sizeof shape);
            for (int k = 0; k < 3; ++k) key.add(&inertia[k], sizeof(double));
            if (b->getInvMass() > 0) {
                dynamic.push_back(b.get());
                collision_pose.push_back(b->getWorldTransform());
            }
        }
        const std::size_t counts[2] = {world.constraints.size(), wheels.size()};
        key.add(counts, sizeof counts);
        world_key = key.value();
    }

    SimulationState save() const;
    void restore(const SimulationState& st);

    btVector3 com_position() const {
        btVector3 p(0, 0, 0);
        for (size_t i = 0; i < train_parts.size(); ++i) p += part_mass[i] * train_parts[i]->getCenterOfMassPosition();
        return p / train.total_mass;
    }
    btVector3 com_velocity() const {
        btVector3 v(0, 0, 0);
        for (size_t i = 0; i < train_parts.size(); ++i) v += part_mass[i] * train_parts[i]->getLinearVelocity();
        return v / train.total_mass;
    }

    void measure(WheelState& ws) {
        const btMatrix3x3& car_basis = ws.car->getWorldTransform().getBasis();
        const btQuaternion rel = ws.car->getOrientation().inverse() * ws.wheel->getOrientation();
        const double theta = wrap_pi(2.0 * std::atan2(rel.y(), rel.w()));
        ws.s.phi += wrap_pi(theta - ws.s.theta_prev);
        ws.s.theta_prev = theta;
        const btVector3 axle(car_basis[0][1], car_basis[1][1], car_basis[2][1]);  // car's +y in world
        ws.s.axle = {axle.x(), axle.y(), axle.z()};
        ws.s.omega = (ws.wheel->getAngularVelocity() - ws.car->getAngularVelocity()).dot(axle);
    }

    void apply_joint_springs() {
        const JointSpec& j = spec.joint;
        for (size_t i = 0; i < train.joints.size(); ++i) {
            btRigidBody* a = train.bodies[i];
            btRigidBody* b = train.bodies[i + 1];
            const btMatrix3x3& ba = a->getWorldTransform().getBasis();
            const btMatrix3x3& bb = b->getWorldTransform().getBasis();
            const btVector3 yaw_axis(ba[0][2], ba[1][2], ba[2][2]);    // front car's z
            const btVector3 pitch_axis(bb[0][1], bb[1][1], bb[2][1]);  // rear car's y
            double yaw, pitch;
            joint_angles(ba, bb, yaw, pitch);
            const btVector3 rel_w = b->getAngularVelocity() - a->getAngularVelocity();
            const double tau_yaw = -j.stiffness * yaw - j.damping * rel_w.dot(yaw_axis);
            const double tau_pitch = -j.stiffness * pitch - j.damping * rel_w.dot(pitch_axis);
            const btVector3 torque = tau_yaw * yaw_axis + tau_pitch * pitch_axis;
            b->applyTorque(torque);
            a->applyTorque(-torque);
        }
    }

    static void joint_angles(const btMatrix3x3& ba, const btMatrix3x3& bb, double& yaw, double& pitch) {
        // Rear car's forward axis in the front car's frame: f = Ba^T Bb e_x.
        const btVector3 fw(bb[0][0], bb[1][0], bb[2][0]);
        const double fx = ba[0][0] * fw.x() + ba[1][0] * fw.y() + ba[2][0] * fw.z();
        const double fy = ba[0][1] * fw.x() + ba[1][1] * fw.y() + ba[2][1] * fw.z();
        const double fz = ba[0][2] * fw.x() + ba[1][2] * fw.y() + ba[2][2] * fw.z();
        yaw = std::atan2(fy, fx);
        pitch = std::atan2(-fz, std::sqrt(fx * fx + fy * fy));
    }

    void step() {
        if (status != RunStatus::ok) return;
        const bool control = step_count % spec.numerics.control_every == 0;
        for (WheelState& ws : wheels) {
            measure(ws);
            if (control) {
                ws.s.x = advance_membrane(ws.s.x, ws.s.phi, decay);
                ws.s.torque = wheel_torque(ws.params(), ws.s.x, ws.s.phi, ws.s.omega);
            }
            const btVector3 torque = ws.s.torque * ws.axle();
            ws.wheel->applyTorque(torque);
            ws.car->applyTorque(-torque);
        }
        apply_joint_springs();
        for (std::size_t i = 0; i < dynamic.size(); ++i) collision_pose[i] = dynamic[i]->getWorldTransform();
        const auto t0 = std::chrono::steady_clock::now();
        world.dynamics.stepSimulation(spec.numerics.dt, 0, spec.numerics.dt);
        bullet_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++step_count;
    }

    double time() const { return static_cast<double>(step_count) * spec.numerics.dt; }

    // Tilts gravity for the ground's grade (the world's and every body's copy).
    void set_grade(double g) {
        const SlopeGravity s = slope_gravity(spec.arena.gravity, g);
        arena.gravity = btVector3(s.x, 0, s.z);
        world.dynamics.setGravity(arena.gravity);
        grade = g;
    }

    void apply(const Change& c) {
        switch (c.kind) {
            case Change::drive:
                for (WheelState& ws : wheels) {
                    ws.s.k = c.a;
                    ws.s.a = c.b;
                }
                break;
            case Change::slope:
                set_grade(c.a);
                break;
            case Change::perturb: {
                WheelState& ws = wheels.at(static_cast<std::size_t>(c.wheel));
                ws.s.x += c.a;
                ws.s.phi += c.b;
                break;
            }
            case Change::restore:
                restore(*c.state);
                changes.clear();  // the state holds all history before it
                break;
        }
        changes.push_back(c);
    }

    // Checks every dynamic body and the controllers; sets status and message on failure.
    bool check_health() {
        auto fail = [&](const std::string& why) {
            status = RunStatus::diverged;
            std::ostringstream s;
            s << "t = " << time() << " s: " << why;
            message = s.str();
            return false;
        };
        const HealthLimits lim{start_pos, spec.numerics.max_distance, spec.numerics.max_speed};
        for (auto [bodies, what] : {std::pair{&train.bodies, "car body"}, std::pair{&train.wheels, "wheel"},
                                    std::pair{&arena.boxes, "box"}})
            for (const btRigidBody* b : *bodies) {
                const std::string why = health_problem(b, what, lim);
                if (!why.empty()) return fail(why);
            }
        for (const WheelState& ws : wheels)
            if (!std::isfinite(ws.s.x) || !std::isfinite(ws.s.phi)) return fail("non-finite controller state");
        return true;
    }

    void observe(Observation& o) {
        o.t = time();
        for (std::size_t w = 0; w < wheels.size(); ++w) {
            WheelState& ws = wheels[w];
            measure(ws);  // idempotent: refreshes phi/omega to the current state
            o.omega[w] = ws.s.omega;
            o.phi[w] = ws.s.phi;
            o.x[w] = ws.s.x;
        }
        const btRigidBody* head = train.bodies.front();
        const btRigidBody* tail = train.bodies.back();
        o.head = head->getCenterOfMassPosition();
        o.tail = tail->getCenterOfMassPosition();
        o.head_heading = heading_of(head);
        o.tail_heading = heading_of(tail);
        o.com = com_position();
        o.com_velocity = com_velocity();
        for (std::size_t i = 0; i < train.joints.size(); ++i)
            joint_angles(train.bodies[i]->getWorldTransform().getBasis(), train.bodies[i + 1]->getWorldTransform().getBasis(),
                         o.joint_yaw[i], o.joint_pitch[i]);
        for (auto [bodies, out] : {std::pair{&train.bodies, &o.car_pose}, std::pair{&arena.boxes, &o.box_pose}})
            for (std::size_t i = 0; i < bodies->size(); ++i) {
                const btRigidBody* b = (*bodies)[i];
                const btVector3& p = b->getCenterOfMassPosition();
                (*out)[3 * i] = p.x();
                (*out)[3 * i + 1] = p.y();
                (*out)[3 * i + 2] = heading_of(b);
            }
    }

    static double heading_of(const btRigidBody* b) {
        const btMatrix3x3& m = b->getWorldTransform().getBasis();
        return std::atan2(m[1][0], m[0][0]);
    }

    RunRecord run(const RunControl& control);
};

SimulationState Simulation::Impl::save() const {
    SimulationState st;
    st.world_key = world_key;
    for (std::size_t i = 0; i < dynamic.size(); ++i) {
        const btRigidBody* b = dynamic[i];
        BodyState bs;
        put(b->getWorldTransform().getBasis(), bs.basis);
        put(b->getWorldTransform().getOrigin(), bs.origin);
        put(b->getLinearVelocity(), bs.velocity);
        put(b->getAngularVelocity(), bs.angular_velocity);
        put(b->getInterpolationWorldTransform().getBasis(), bs.interpolation_basis);
        put(b->getInterpolationWorldTransform().getOrigin(), bs.interpolation_origin);
        put(b->getInterpolationLinearVelocity(), bs.interpolation_velocity);
        put(b->getInterpolationAngularVelocity(), bs.interpolation_angular_velocity);
        put(collision_pose[i].getBasis(), bs.collision_basis);
        put(collision_pose[i].getOrigin(), bs.collision_origin);
        bs.deactivation_time = b->getDeactivationTime();
        st.bodies.push_back(bs);
    }
    for (const WheelState& ws : wheels) st.wheels.push_back(ws.s);
    st.slope = grade;
    st.steps = step_count;
    st.status = status;
    st.message = message;
    put(start_pos, st.start_com);
    // Bullet's const-incorrect API: reading the pairs does not change the world.
    auto& w = const_cast<btDiscreteDynamicsWorld&>(world.dynamics);
    st.contacts = std::make_shared<const detail::ContactCache>(detail::save_contacts(w));
    st.joint_impulses = world.solver.joint_impulses;
    return st;
}

void Simulation::Impl::restore(const SimulationState& st) {
    if (st.world_key != world_key || st.bodies.size() != dynamic.size() || st.wheels.size() != wheels.size())
        throw InvalidSpec("restore_state: the state belongs to a simulation of another spec");
    set_grade(st.slope);
    // 1. The collision detection of the saved world's last step, at its poses: the same
    //    pairs and manifolds come to exist (engine/detail/contact_cache.hpp).
    for (std::size_t i = 0; i < dynamic.size(); ++i) {
        const BodyState& bs = st.bodies[i];
        const btTransform cp = pose(bs.collision_basis, bs.collision_origin);
        dynamic[i]->setWorldTransform(cp);
        dynamic[i]->setInterpolationWorldTransform(cp);
        collision_pose[i] = cp;
    }
    world.dynamics.performDiscreteCollisionDetection();
    // 2. Their points as saved.
    detail::restore_contacts(world.dynamics, st.contacts ? *st.contacts : detail::ContactCache{});
    world.solver.joint_impulses = st.joint_impulses;
    // 3. Bodies as saved (setCenterOfMassTransform also refreshes the world inertia tensor,
    //    as the end of a step does).
    for (std::size_t i = 0; i < dynamic.size(); ++i) {
        const BodyState& bs = st.bodies[i];
        btRigidBody* b = dynamic[i];
        b->setCenterOfMassTransform(pose(bs.basis, bs.origin));
        b->setLinearVelocity(vec(bs.velocity));
        b->setAngularVelocity(vec(bs.angular_velocity));
        b->setInterpolationWorldTransform(pose(bs.interpolation_basis, bs.interpolation_origin));
        b->setInterpolationLinearVelocity(vec(bs.interpolation_velocity));
        b->setInterpolationAngularVelocity(vec(bs.interpolation_angular_velocity));
        b->setDeactivationTime(bs.deactivation_time);
        b->clearForces();
    }
    for (std::size_t w = 0; w < wheels.size(); ++w) wheels[w].s = st.wheels[w];
    step_count = st.steps;
    status = st.status;
    message = st.message;
    start_pos = vec(st.start_com);
}

RunRecord Simulation::Impl::run(const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    const double bullet0 = bullet_seconds;
    const NumericsSpec& n = spec.numerics;
    const long long last = std::llround(n.duration / n.dt);
    Recorder rec(n, spec.arena.heading, arena.uphill, static_cast<int>(wheels.size()),
                 static_cast<int>(train.joints.size()), last - step_count);
    Observation o;
    for (auto* v : {&o.omega, &o.phi, &o.x}) v->assign(wheels.size(), 0.0);
    for (auto* v : {&o.joint_yaw, &o.joint_pitch}) v->assign(train.joints.size(), 0.0);
    o.car_pose.assign(3 * train.bodies.size(), 0.0);
    o.box_pose.assign(3 * arena.boxes.size(), 0.0);
    auto sample = [&]() {
        if (!check_health()) return false;
        observe(o);
        rec.add(o);
        return true;
    };
    const bool checks = control.settled && control.check_every > 0;
    double next_check = checks ? (std::floor(time() / control.check_every) + 1) * control.check_every : 0;
    SettleVerdict verdict;
    const long long every = rec.every();
    bool healthy = step_count % every != 0 || sample();
    while (healthy && step_count < last) {
        step();
        if (step_count % every == 0 || step_count == last) {
            healthy = sample();
            if (control.interrupt && control.interrupt())
                throw RunStopped("stopped at t = " + std::to_string(time()) + " s");
            if (healthy && checks && time() >= next_check - 1e-9 && step_count < last) {
                next_check += control.check_every;
                verdict = control.settled(rec.so_far());
                if (verdict.settled) break;
            }
        }
    }
    RunRecord r = rec.finish(verdict.settled ? verdict.from : n.transient);
    r.status = status;
    r.message = message;
    r.stopped_at = time();
    r.stop_reason = verdict.settled ? verdict.reason : status == RunStatus::ok ? "duration" : to_string(status);
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.bullet_seconds = bullet_seconds - bullet0;
    return r;
}

namespace {
SimSpec checked(const SimSpec& spec) {
    const auto errors = spec.validate();
    if (!errors.empty()) {
        std::string msg = "invalid simulation spec:";
        for (const auto& e : errors) msg += "\n  " + e.text();
        throw InvalidSpec(msg);
    }
    return spec;
}
}  // namespace

Simulation::Simulation(const SimSpec& spec) : impl_(std::make_unique<Impl>(checked(spec))) {}
Simulation::~Simulation() = default;
void Simulation::step() { impl_->step(); }
void Simulation::advance(double seconds) {
    // as long as a run may be (the parameter table's longest duration): a span beyond it, or
    // not finite, rounded to a step count that overflows and did nothing
    if (!(seconds >= 0 && seconds <= kMaxAdvanceSeconds))
        throw InvalidSpec("advance: the span must be >= 0 and <= 1e7 s, got " + exact(seconds));
    const long long n = std::llround(seconds / impl_->spec.numerics.dt);
    for (long long i = 0; i < n && impl_->status == RunStatus::ok; ++i) impl_->step();
    impl_->check_health();
}
RunRecord Simulation::run(const std::function<bool()>& stop) {
    RunControl c;
    c.interrupt = stop;
    return impl_->run(c);
}
RunRecord Simulation::run(const RunControl& control) { return impl_->run(control); }
void Simulation::set_drive(double k, double a) {
    // the parameter table's ranges, as a spec's (a NaN k ran on with omega NaN and status ok)
    for (const auto& [name, v] : {std::pair<const char*, double>{"k", k}, {"a", a}})
        if (const std::string why = check_parameter(*find_parameter(name), v); !why.empty())
            throw InvalidSpec(std::string("set_drive: ") + name + ": " + why);
    impl_->apply({Change::drive, impl_->step_count, -1, k, a});
}
void Simulation::set_slope(double grade) {
    if (!(grade >= -1 && grade <= 1)) throw InvalidSpec("slope: must be >= -1 and <= 1");
    impl_->apply({Change::slope, impl_->step_count, -1, grade, 0});
}
void Simulation::perturb_wheel(int i, double dx, double dphi) {
    if (i < 0 || i >= wheels()) throw InvalidSpec("perturb_wheel: no wheel " + std::to_string(i));
    if (!std::isfinite(dx) || !std::isfinite(dphi)) throw InvalidSpec("perturb_wheel: dx and dphi must be finite");
    impl_->apply({Change::perturb, impl_->step_count, i, dx, dphi});
}
SimulationState Simulation::save_state() const { return impl_->save(); }
void Simulation::restore_state(const SimulationState& state) {
    impl_->apply({Change::restore, state.steps, -1, 0, 0, std::make_shared<const SimulationState>(state)});
}
std::unique_ptr<Simulation> Simulation::clone() const {
    auto c = std::make_unique<Simulation>(impl_->spec);
    c->restore_state(save_state());
    return c;
}
std::unique_ptr<Simulation> Simulation::replay_clone() const {
    auto c = std::make_unique<Simulation>(impl_->spec);
    for (const Change& ch : impl_->changes) {
        if (ch.kind != Change::restore)
            while (c->impl_->step_count < ch.step) c->impl_->step();
        c->impl_->apply(ch);
    }
    while (c->impl_->step_count < impl_->step_count) c->impl_->step();
    c->impl_->status = impl_->status;
    c->impl_->message = impl_->message;
    return c;
}
double Simulation::time() const { return impl_->time(); }
long long Simulation::steps() const { return impl_->step_count; }
RunStatus Simulation::status() const { return impl_->status; }
const std::string& Simulation::message() const { return impl_->message; }
const SimSpec& Simulation::spec() const { return impl_->spec; }
int Simulation::wheels() const { return static_cast<int>(impl_->wheels.size()); }
WheelObservation Simulation::wheel(int i) const {
    const WheelState& ws = impl_->wheels.at(static_cast<size_t>(i));
    return {ws.s.phi, ws.s.omega, ws.s.x, ws.s.torque};
}
void Simulation::centre_of_mass(double pos[3], double vel[3]) const {
    const btVector3 p = impl_->com_position(), v = impl_->com_velocity();
    for (int k = 0; k < 3; ++k) {
        pos[k] = p[k];
        vel[k] = v[k];
    }
}
void Simulation::box_position(int i, double pos[3]) const {
    const btVector3& p = impl_->arena.boxes.at(static_cast<size_t>(i))->getCenterOfMassPosition();
    for (int k = 0; k < 3; ++k) pos[k] = p[k];
}

int Simulation::contact_points() const {
    int n = 0;
    btCollisionDispatcher& d = impl_->world.dispatcher;
    for (int i = 0; i < d.getNumManifolds(); ++i) n += d.getManifoldByIndexInternal(i)->getNumContacts();
    return n;
}
double Simulation::bullet_seconds() const { return impl_->bullet_seconds; }

RunRecord simulate(const SimSpec& spec) {
    Simulation sim(spec);
    return sim.run();
}

}  // namespace snake
