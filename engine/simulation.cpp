#include "engine/simulation.hpp"

#include "engine/arena_builder.hpp"
#include "engine/bullet_world.hpp"
#include "engine/controller.hpp"
#include "engine/train_builder.hpp"

#include <chrono>
#include <cstdint>
#include <cmath>
#include <mutex>
#include <sstream>

namespace snake {

namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap_pi(double a) {
    // to (-pi, pi]
    a = std::fmod(a + kPi, 2 * kPi);
    if (a <= 0) a += 2 * kPi;
    return a - kPi;
}

void disable_bullet_profiler() {
    // Bullet's built-in profiler keeps global per-thread trees; it costs time and is not
    // needed headless. Installed once, before any world steps.
    static std::once_flag once;
    std::call_once(once, [] {
        btSetCustomEnterProfileZoneFunc([](const char*) {});
        btSetCustomLeaveProfileZoneFunc([] {});
    });
}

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

struct WheelState {
    NeuronParams p;
    btRigidBody* wheel;
    btRigidBody* car;
    double phi;        // unwrapped measured angle
    double theta_prev; // last wrapped hinge angle
    double omega;
    double x;
    double torque;
    btVector3 axle;    // the car's +y in world, as of the last measurement
};

}  // namespace

const char* to_string(RunStatus s) { return s == RunStatus::ok ? "ok" : "diverged"; }

struct Change {
    enum Kind { drive, slope, perturb } kind;
    long long step;
    int wheel;
    double a, b;
};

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

    explicit Impl(const SimSpec& s) : spec(s) {
        disable_bullet_profiler();
        world.solver.setRandSeed(0);
        btContactSolverInfo& info = world.dynamics.getSolverInfo();
        info.m_numIterations = spec.numerics.solver_iterations;
        info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
        // Two friction rows per contact (a friction pyramid, as ODE's): with Bullet's
        // default single row along the momentary slip, a rolling wheel's sideways grip
        // depends on the direction of its tiny slip.
        info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

        arena = build_arena(world, spec.arena);
        train = build_train(world, spec, 0.0, 0.0, spec.arena.heading);

        const ControllerSpec& c = spec.controller;
        h = spec.numerics.dt * spec.numerics.control_every;
        decay = membrane_decay(h, c.tau);
        const double phi0 = c.reverse ? -c.phi0 : c.phi0;
        for (size_t w = 0; w < train.wheels.size(); ++w) {
            WheelState ws{};
            ws.p = NeuronParams{c.a, c.tau, train.wheel_k[w], train.wheel_radius[w], c.wheel_friction};
            ws.wheel = train.wheels[w];
            ws.car = train.bodies[w / 2];
            ws.phi = phi0 + replica_shift(spec.seed, w);
            ws.theta_prev = 0;
            ws.omega = 0;
            ws.x = c.x0;
            ws.torque = 0;
            wheels.push_back(ws);
        }
        for (btRigidBody* b : train.bodies) train_parts.push_back(b);
        for (btRigidBody* b : train.wheels) train_parts.push_back(b);
        for (btRigidBody* b : train_parts) {
            part_mass.push_back(1.0 / b->getInvMass());
            prepare_for_soft_ground(b);
        }
        start_pos = com_position();
    }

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
        ws.phi += wrap_pi(theta - ws.theta_prev);
        ws.theta_prev = theta;
        ws.axle = btVector3(car_basis[0][1], car_basis[1][1], car_basis[2][1]);  // car's +y in world
        ws.omega = (ws.wheel->getAngularVelocity() - ws.car->getAngularVelocity()).dot(ws.axle);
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
                ws.x = advance_membrane(ws.x, ws.phi, decay);
                ws.torque = wheel_torque(ws.p, ws.x, ws.phi, ws.omega);
            }
            ws.wheel->applyTorque(ws.torque * ws.axle);
            ws.car->applyTorque(-ws.torque * ws.axle);
        }
        apply_joint_springs();
        const auto t0 = std::chrono::steady_clock::now();
        world.dynamics.stepSimulation(spec.numerics.dt, 0, spec.numerics.dt);
        bullet_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++step_count;
    }

    double time() const { return static_cast<double>(step_count) * spec.numerics.dt; }

    void apply(const Change& c) {
        switch (c.kind) {
            case Change::drive:
                for (WheelState& ws : wheels) {
                    ws.p.k = c.a;
                    ws.p.a = c.b;
                }
                break;
            case Change::slope: {
                const double theta = std::atan(c.a);
                arena.gravity = btVector3(-spec.arena.gravity * std::sin(theta), 0, -spec.arena.gravity * std::cos(theta));
                world.dynamics.setGravity(arena.gravity);
                break;
            }
            case Change::perturb: {
                WheelState& ws = wheels.at(static_cast<std::size_t>(c.wheel));
                ws.x += c.a;
                ws.phi += c.b;
                break;
            }
        }
        changes.push_back(c);
    }

    // Checks every dynamic body; sets status and message on failure.
    bool check_health() {
        auto fail = [&](const std::string& why) {
            status = RunStatus::diverged;
            std::ostringstream s;
            s << "t = " << time() << " s: " << why;
            message = s.str();
            return false;
        };
        auto check = [&](btRigidBody* b, const char* what) {
            const btVector3& p = b->getCenterOfMassPosition();
            const btVector3& v = b->getLinearVelocity();
            const btVector3& w = b->getAngularVelocity();
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k]))
                    return fail(std::string("non-finite state of a ") + what);
            if ((p - start_pos).length() > spec.numerics.max_distance)
                return fail(std::string("a ") + what + " left the arena (max_distance)");
            if (v.length() > spec.numerics.max_speed)
                return fail(std::string("a ") + what + " exceeded max_speed");
            return true;
        };
        for (btRigidBody* b : train.bodies) if (!check(b, "car body")) return false;
        for (btRigidBody* b : train.wheels) if (!check(b, "wheel")) return false;
        for (btRigidBody* b : arena.boxes) if (!check(b, "box")) return false;
        for (const WheelState& ws : wheels)
            if (!std::isfinite(ws.x) || !std::isfinite(ws.phi)) return fail("non-finite controller state");
        return true;
    }

    static double heading_of(const btRigidBody* b) {
        const btMatrix3x3& m = b->getWorldTransform().getBasis();
        return std::atan2(m[1][0], m[0][0]);
    }

    RunRecord run();
};

RunRecord Simulation::Impl::run() {
    const auto wall0 = std::chrono::steady_clock::now();
    const double bullet0 = bullet_seconds;
    const NumericsSpec& n = spec.numerics;
    RunRecord r;
    r.wheels = static_cast<int>(wheels.size());
    r.joints = static_cast<int>(train.joints.size());
    const long long every = std::max<long long>(1, std::llround(1.0 / (n.record_rate * n.dt)));
    const long long last = std::llround(n.duration / n.dt);
    const size_t expected = static_cast<size_t>((last - step_count) / every + 1);
    r.t.reserve(expected);
    for (auto* v : {&r.omega, &r.phi, &r.x}) v->reserve(expected * wheels.size());
    r.head_pose.reserve(expected * 4);
    r.tail_pose.reserve(expected * 4);
    r.com.reserve(expected * 3);
    r.joint_yaw.reserve(expected * train.joints.size());
    r.joint_pitch.reserve(expected * train.joints.size());
    r.v_slope.reserve(expected);

    double head_unwrapped = 0, tail_unwrapped = 0, head_prev = 0, tail_prev = 0;
    bool first = true;
    const btVector3 fwd0(std::cos(spec.arena.heading), std::sin(spec.arena.heading), 0);
    double sum_omega = 0, sum_abs = 0, sum_speed = 0, sum_fwd = 0, sum_slope = 0;
    long long nstat = 0;
    btVector3 stat_start(0, 0, 0), stat_end(0, 0, 0);
    double t_stat0 = 0, t_stat1 = 0;

    auto sample = [&]() {
        if (!check_health()) return false;
        const double t = time();
        r.t.push_back(t);
        for (WheelState& ws : wheels) {
            measure(ws);  // idempotent: refreshes phi/omega to the current state
            r.omega.push_back(ws.omega);
            r.phi.push_back(ws.phi);
            r.x.push_back(ws.x);
        }
        const btRigidBody* head = train.bodies.front();
        const btRigidBody* tail = train.bodies.back();
        const double hh = heading_of(head), th = heading_of(tail);
        if (first) {
            head_unwrapped = hh;
            tail_unwrapped = th;
        } else {
            head_unwrapped += wrap_pi(hh - head_prev);
            tail_unwrapped += wrap_pi(th - tail_prev);
        }
        head_prev = hh;
        tail_prev = th;
        first = false;
        for (auto [b, hd, out] : {std::tuple{head, head_unwrapped, &r.head_pose}, std::tuple{tail, tail_unwrapped, &r.tail_pose}}) {
            const btVector3& p = b->getCenterOfMassPosition();
            out->insert(out->end(), {p.x(), p.y(), p.z(), hd});
        }
        const btVector3 c = com_position();
        const btVector3 v = com_velocity();
        r.com.insert(r.com.end(), {c.x(), c.y(), c.z()});
        for (size_t i = 0; i < train.joints.size(); ++i) {
            double yaw, pitch;
            joint_angles(train.bodies[i]->getWorldTransform().getBasis(), train.bodies[i + 1]->getWorldTransform().getBasis(),
                         yaw, pitch);
            r.joint_yaw.push_back(yaw);
            r.joint_pitch.push_back(pitch);
        }
        const double vs = v.dot(arena.uphill);
        r.v_slope.push_back(vs);
        if (t >= n.transient - 1e-12) {
            if (nstat == 0) {
                stat_start = c;
                t_stat0 = t;
            }
            stat_end = c;
            t_stat1 = t;
            for (const WheelState& ws : wheels) {
                sum_omega += ws.omega;
                sum_abs += std::fabs(ws.omega);
            }
            sum_speed += std::hypot(v.x(), v.y());
            sum_fwd += v.dot(fwd0);
            sum_slope += vs;
            ++nstat;
        }
        return true;
    };

    bool healthy = step_count % every != 0 || sample();
    while (healthy && step_count < last) {
        step();
        if (step_count % every == 0 || step_count == last) healthy = sample();
    }
    r.status = status;
    r.message = message;
    if (nstat > 0) {
        const double nw = static_cast<double>(nstat) * static_cast<double>(wheels.size());
        r.stats.mean_omega = sum_omega / nw;
        r.stats.mean_abs_omega = sum_abs / nw;
        r.stats.mean_speed = sum_speed / static_cast<double>(nstat);
        r.stats.mean_v_forward = sum_fwd / static_cast<double>(nstat);
        r.stats.mean_v_slope = sum_slope / static_cast<double>(nstat);
        const btVector3 d = stat_end - stat_start;
        r.stats.displacement = std::hypot(d.x(), d.y());
        r.stats.window = t_stat1 - t_stat0;
    }
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.bullet_seconds = bullet_seconds - bullet0;
    return r;
}

namespace {
SimSpec checked(const SimSpec& spec) {
    const auto errors = spec.validate();
    if (!errors.empty()) {
        std::string msg = "invalid simulation spec:";
        for (const auto& e : errors) msg += "\n  " + e;
        throw InvalidSpec(msg);
    }
    return spec;
}
}  // namespace

Simulation::Simulation(const SimSpec& spec) : impl_(std::make_unique<Impl>(checked(spec))) {}
Simulation::~Simulation() = default;
void Simulation::step() { impl_->step(); }
void Simulation::advance(double seconds) {
    const long long n = std::llround(seconds / impl_->spec.numerics.dt);
    for (long long i = 0; i < n && impl_->status == RunStatus::ok; ++i) impl_->step();
    impl_->check_health();
}
RunRecord Simulation::run() { return impl_->run(); }
void Simulation::set_drive(double k, double a) { impl_->apply({Change::drive, impl_->step_count, -1, k, a}); }
void Simulation::set_slope(double grade) {
    if (!(grade >= -1 && grade <= 1)) throw InvalidSpec("slope: must be >= -1 and <= 1");
    impl_->apply({Change::slope, impl_->step_count, -1, grade, 0});
}
void Simulation::perturb_wheel(int i, double dx, double dphi) {
    if (i < 0 || i >= wheels()) throw InvalidSpec("perturb_wheel: no wheel " + std::to_string(i));
    impl_->apply({Change::perturb, impl_->step_count, i, dx, dphi});
}
std::unique_ptr<Simulation> Simulation::clone() const {
    auto c = std::make_unique<Simulation>(impl_->spec);
    for (const Change& ch : impl_->changes) {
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
    return {ws.phi, ws.omega, ws.x, ws.torque};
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

std::uint64_t RunRecord::hash() const {
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&](const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < bytes; ++i) {
            h ^= p[i];
            h *= 1099511628211ULL;
        }
    };
    for (const auto* v : {&t, &omega, &phi, &x, &head_pose, &tail_pose, &com, &joint_yaw, &joint_pitch, &v_slope})
        mix(v->data(), v->size() * sizeof(double));
    const int st = static_cast<int>(status);
    mix(&st, sizeof st);
    return h;
}

}  // namespace snake
