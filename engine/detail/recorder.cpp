#include "engine/detail/recorder.hpp"

#include "base/constants.hpp"

#include <cmath>
#include <tuple>

namespace snake::detail {

Recorder::Recorder(const NumericsSpec& n, double heading, const btVector3& uphill, int wheels, int joints,
                   long long steps_left)
    : n_(n), fwd0_(std::cos(heading), std::sin(heading), 0), uphill_(uphill) {
    every_ = std::max<long long>(1, std::llround(1.0 / (n.record_rate * n.dt)));
    r_.wheels = wheels;
    r_.joints = joints;
    const auto expected = static_cast<std::size_t>(steps_left / every_ + 1);
    const auto W = static_cast<std::size_t>(wheels), J = static_cast<std::size_t>(joints);
    r_.t.reserve(expected);
    for (auto* v : {&r_.omega, &r_.phi, &r_.x}) v->reserve(expected * W);
    r_.head_pose.reserve(expected * 4);
    r_.tail_pose.reserve(expected * 4);
    r_.com.reserve(expected * 3);
    r_.joint_yaw.reserve(expected * J);
    r_.joint_pitch.reserve(expected * J);
    r_.v_slope.reserve(expected);
    speed_.reserve(expected);
    forward_.reserve(expected);
    r_.pose.reserve(expected * 3 * (W / 2));
}

void Recorder::add(const Observation& o) {
    r_.t.push_back(o.t);
    for (std::size_t w = 0; w < o.omega.size(); ++w) {
        r_.omega.push_back(o.omega[w]);
        r_.phi.push_back(o.phi[w]);
        r_.x.push_back(o.x[w]);
    }
    if (first_) {
        head_unwrapped_ = o.head_heading;
        tail_unwrapped_ = o.tail_heading;
    } else {
        head_unwrapped_ += wrap_pi(o.head_heading - head_prev_);
        tail_unwrapped_ += wrap_pi(o.tail_heading - tail_prev_);
    }
    head_prev_ = o.head_heading;
    tail_prev_ = o.tail_heading;
    first_ = false;
    for (auto [p, hd, out] : {std::tuple{&o.head, head_unwrapped_, &r_.head_pose}, std::tuple{&o.tail, tail_unwrapped_, &r_.tail_pose}})
        out->insert(out->end(), {p->x(), p->y(), p->z(), hd});
    r_.com.insert(r_.com.end(), {o.com.x(), o.com.y(), o.com.z()});
    for (std::size_t j = 0; j < o.joint_yaw.size(); ++j) {
        r_.joint_yaw.push_back(o.joint_yaw[j]);
        r_.joint_pitch.push_back(o.joint_pitch[j]);
    }
    r_.pose.insert(r_.pose.end(), o.car_pose.begin(), o.car_pose.end());
    r_.box_pose.insert(r_.box_pose.end(), o.box_pose.begin(), o.box_pose.end());
    const btVector3& v = o.com_velocity;
    r_.v_slope.push_back(v.dot(uphill_));
    speed_.push_back(std::hypot(v.x(), v.y()));
    forward_.push_back(v.dot(fwd0_));
}

RunStats Recorder::stats(double from, double to) const {
    // Sums in sample order, wheels within a sample in order: a run's statistics do not depend
    // on whether they are asked for during the run or at its end.
    RunStats s;
    s.from = from;  // where a window without samples would have begun
    std::size_t i = 0;
    const std::size_t T = r_.t.size(), W = static_cast<std::size_t>(r_.wheels);
    while (i < T && r_.t[i] < from - 1e-12) ++i;
    double sum_omega = 0, sum_abs = 0, sum_speed = 0, sum_fwd = 0, sum_slope = 0;
    long long n = 0;
    const std::size_t first = i;
    for (; i < T && r_.t[i] <= to + 1e-12; ++i, ++n) {
        for (std::size_t w = 0; w < W; ++w) {
            sum_omega += r_.omega[i * W + w];
            sum_abs += std::fabs(r_.omega[i * W + w]);
        }
        sum_speed += speed_[i];
        sum_fwd += forward_[i];
        sum_slope += r_.v_slope[i];
    }
    if (n == 0) return s;
    const std::size_t lastI = i - 1;
    const double ns = static_cast<double>(n), nw = ns * static_cast<double>(W);
    s.mean_omega = sum_omega / nw;
    s.mean_abs_omega = sum_abs / nw;
    s.mean_speed = sum_speed / ns;
    s.mean_v_forward = sum_fwd / ns;
    s.mean_v_slope = sum_slope / ns;
    s.displacement = std::hypot(r_.com[3 * lastI] - r_.com[3 * first], r_.com[3 * lastI + 1] - r_.com[3 * first + 1]);
    s.window = r_.t[lastI] - r_.t[first];
    s.from = r_.t[first];
    return s;
}

RunRecord Recorder::finish(double from) {
    r_.stats = stats(from, r_.t.empty() ? from : r_.t.back());
    return std::move(r_);
}

std::string health_problem(const btRigidBody* b, const char* what, const HealthLimits& lim) {
    const btVector3& p = b->getCenterOfMassPosition();
    const btVector3& v = b->getLinearVelocity();
    const btVector3& w = b->getAngularVelocity();
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(p[k]) || !std::isfinite(v[k]) || !std::isfinite(w[k]))
            return std::string("non-finite state of a ") + what;
    if ((p - lim.start).length() > lim.max_distance) return std::string("a ") + what + " left the arena (max_distance)";
    if (v.length() > lim.max_speed) return std::string("a ") + what + " exceeded max_speed";
    return {};
}

}  // namespace snake::detail
