#include "sweeps/studies/robot_twin.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace snake {

namespace {

constexpr int kPerBody = 12;

struct StateSnapshot : TwinSystem::Snapshot {
    SimulationState state;
};

Eigen::Matrix3d matrix(const std::array<double, 9>& b) {
    Eigen::Matrix3d m;
    m << b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8];
    return m;
}

// Rotation vector of R (rad): axis times angle.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
    Eigen::Quaterniond q(r);
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    const Eigen::Vector3d v = q.vec();
    const double s = v.norm();
    if (s < 1e-300) return Eigen::Vector3d::Zero();
    return v * (2.0 * std::atan2(s, q.w()) / s);
}

Eigen::Matrix3d rotation_of(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle == 0) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace

RobotTwin::RobotTwin(const SimSpec& spec, const SimulationState* start)
    : reference_(spec),
      twin_(spec),
      length_(spec.car_at(0).wheel_radius),
      translate_(spec.arena.walls.empty() && spec.arena.boxes.empty() && spec.arena.ramps.empty()),
      turn_(translate_ && spec.arena.slope == 0) {
    if (start) reference_.restore_state(*start);
}

int RobotTwin::dimension() const {
    const SimulationState s = reference_.save_state();
    return kPerBody * static_cast<int>(s.bodies.size()) + static_cast<int>(s.wheels.size());
}

std::unique_ptr<TwinSystem::Snapshot> RobotTwin::snapshot() const {
    auto s = std::make_unique<StateSnapshot>();
    s->state = reference_.save_state();
    return s;
}

void RobotTwin::place_twin(const Snapshot& at, const std::vector<double>& d) {
    twin_.restore_state(plus(dynamic_cast<const StateSnapshot&>(at).state, d, length_));
}

std::vector<double> RobotTwin::difference() const {
    const SimulationState ref = reference_.save_state();
    SimulationState twin = twin_.save_state();
    if (translate_) twin = aligned(twin, ref, translate_, turn_);
    return minus(twin, ref, length_);
}

SimulationState RobotTwin::aligned(const SimulationState& b, const SimulationState& a, bool translate, bool turn) {
    SimulationState s = b;
    if (s.bodies.empty()) return s;
    const BodyState &head_a = a.bodies.front(), &head_b = b.bodies.front();
    const double psi = turn ? std::atan2(head_a.basis[3], head_a.basis[0]) - std::atan2(head_b.basis[3], head_b.basis[0])
                            : 0.0;
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d from(head_b.origin[0], head_b.origin[1], 0), to(head_a.origin[0], head_a.origin[1], 0);
    if (psi == 0 && (!translate || from == to)) return s;  // nothing to move (and no rounding)
    auto move_vector = [&](std::array<double, 3>& v) {
        const Eigen::Vector3d r = rz * Eigen::Vector3d(v[0], v[1], v[2]);
        for (int k = 0; k < 3; ++k) v[k] = r[k];
    };
    for (BodyState& body : s.bodies) {
        Eigen::Vector3d p(body.origin[0], body.origin[1], body.origin[2]);
        p = translate ? Eigen::Vector3d(rz * (p - from) + to) : Eigen::Vector3d(rz * p);
        for (int k = 0; k < 3; ++k) body.origin[k] = p[k];
        const Eigen::Matrix3d r = rz * matrix(body.basis);
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col) body.basis[static_cast<std::size_t>(3 * row + col)] = r(row, col);
        move_vector(body.velocity);
        move_vector(body.angular_velocity);
    }
    return s;
}

std::vector<double> RobotTwin::observable(bool twin) const {
    const Simulation& s = twin ? twin_ : reference_;
    std::vector<double> o;
    for (int w = 0; w < s.wheels(); ++w) {
        const WheelObservation ob = s.wheel(w);
        o.push_back(ob.omega);
        o.push_back(ob.x);
    }
    double p[3], v[3];
    s.centre_of_mass(p, v);
    o.push_back(v[0]);
    o.push_back(v[1]);
    return o;
}

bool RobotTwin::healthy() const {
    return reference_.status() == RunStatus::ok && twin_.status() == RunStatus::ok;
}

std::string RobotTwin::norm() const {
    return "robot: Euclidean in (position / L, rotation vector, velocity * 1 s / L, angular velocity * 1 s) of "
           "every dynamic body and every wheel's potential x; L = wheel radius = " +
           std::to_string(length_) + " m";
}

std::vector<double> RobotTwin::minus(const SimulationState& b, const SimulationState& a, double length) {
    std::vector<double> d;
    d.reserve(kPerBody * b.bodies.size() + b.wheels.size());
    for (std::size_t i = 0; i < a.bodies.size(); ++i) {
        const BodyState &p = a.bodies[i], &q = b.bodies[i];
        for (int k = 0; k < 3; ++k) d.push_back((q.origin[k] - p.origin[k]) / length);
        // (R_q R_p^T is not exactly the identity in floating point when R_q = R_p)
        const Eigen::Vector3d w = q.basis == p.basis ? Eigen::Vector3d::Zero()
                                                     : rotation_vector(matrix(q.basis) * matrix(p.basis).transpose());
        for (int k = 0; k < 3; ++k) d.push_back(w[k]);
        for (int k = 0; k < 3; ++k) d.push_back((q.velocity[k] - p.velocity[k]) / length);
        for (int k = 0; k < 3; ++k) d.push_back(q.angular_velocity[k] - p.angular_velocity[k]);
    }
    for (std::size_t w = 0; w < a.wheels.size(); ++w) d.push_back(b.wheels[w].x - a.wheels[w].x);
    return d;
}

SimulationState RobotTwin::plus(const SimulationState& a, const std::vector<double>& d, double length) {
    SimulationState s = a;
    std::size_t j = 0;
    for (BodyState& b : s.bodies) {
        for (int k = 0; k < 3; ++k) b.origin[k] += length * d[j++];
        const Eigen::Vector3d w(d[j], d[j + 1], d[j + 2]);
        j += 3;
        const Eigen::Matrix3d r = rotation_of(w) * matrix(b.basis);
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col) b.basis[static_cast<std::size_t>(3 * row + col)] = r(row, col);
        for (int k = 0; k < 3; ++k) b.velocity[k] += length * d[j++];
        for (int k = 0; k < 3; ++k) b.angular_velocity[k] += d[j++];
    }
    for (ControllerState& c : s.wheels) c.x += d[j++];
    return s;
}

}  // namespace snake
