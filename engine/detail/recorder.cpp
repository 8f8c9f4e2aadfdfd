#include "engine/detail/recorder.hpp"

#include "engine/base/constants.hpp"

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
    const double vs = v.dot(uphill_);
    r_.v_slope.push_back(vs);
    if (o.t >= n_.transient - 1e-12) {
        if (nstat_ == 0) {
            stat_start_ = o.com;
            t_stat0_ = o.t;
        }
        stat_end_ = o.com;
        t_stat1_ = o.t;
        for (double w : o.omega) {
            sum_omega_ += w;
            sum_abs_ += std::fabs(w);
        }
        sum_speed_ += std::hypot(v.x(), v.y());
        sum_fwd_ += v.dot(fwd0_);
        sum_slope_ += vs;
        ++nstat_;
    }
}

RunRecord Recorder::finish() {
    if (nstat_ > 0) {
        const double ns = static_cast<double>(nstat_);
        const double nw = ns * static_cast<double>(r_.wheels);
        r_.stats.mean_omega = sum_omega_ / nw;
        r_.stats.mean_abs_omega = sum_abs_ / nw;
        r_.stats.mean_speed = sum_speed_ / ns;
        r_.stats.mean_v_forward = sum_fwd_ / ns;
        r_.stats.mean_v_slope = sum_slope_ / ns;
        const btVector3 d = stat_end_ - stat_start_;
        r_.stats.displacement = std::hypot(d.x(), d.y());
        r_.stats.window = t_stat1_ - t_stat0_;
    }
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
