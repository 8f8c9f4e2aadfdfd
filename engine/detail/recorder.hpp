// The recording stage of a run: stores samples at the record rate, unwraps the head's and
// the tail's headings, computes the statistics over any stretch of samples (the run's over
// t >= transient, or over its settled end when it stops early), and checks the health of
// every body (the "diverged" verdict). No stepping here: the simulation hands it one
// Observation per sample.
#pragma once

#include "engine/robot_spec.hpp"
#include "engine/run_record.hpp"

#include <btBulletDynamicsCommon.h>

#include <string>
#include <vector>

namespace snake::detail {

/// One look at the train, filled in place by the simulation (no allocation per sample).
struct Observation {
    double t = 0;                                   ///< s
    std::vector<double> omega, phi, x;              ///< per wheel: rad/s, rad (unwrapped), 1
    btVector3 head, tail;                           ///< m, centres of the first and last car
    double head_heading = 0, tail_heading = 0;      ///< rad, wrapped to (-pi, pi]
    btVector3 com, com_velocity;                    ///< m, m/s
    std::vector<double> joint_yaw, joint_pitch;     ///< rad, per joint
    std::vector<double> car_pose, box_pose;         ///< per car / box: x (m), y (m), yaw (rad, wrapped)
};

class Recorder {
public:
    /// wheels, joints: the train's; heading: the start heading (for v_forward); uphill: unit
    /// vector up the slope; steps_left: physics steps still to run (for reserving).
    Recorder(const NumericsSpec& numerics, double heading, const btVector3& uphill, int wheels, int joints,
             long long steps_left);
    /// Physics steps between samples (>= 1).
    long long every() const { return every_; }
    void add(const Observation& o);
    /// The samples so far (statistics not filled).
    const RunRecord& so_far() const { return r_; }
    /// Statistics over the samples with from <= t <= to (s); zeros where there is none.
    RunStats stats(double from, double to) const;
    /// Hands over the record with its statistics over t >= from; status, message, the stop and
    /// timings are the caller's.
    RunRecord finish(double from);

private:
    NumericsSpec n_;
    btVector3 fwd0_, uphill_;
    long long every_ = 1;
    RunRecord r_;
    bool first_ = true;
    double head_unwrapped_ = 0, tail_unwrapped_ = 0, head_prev_ = 0, tail_prev_ = 0;
    std::vector<double> speed_, forward_;  ///< m/s per sample: planar speed, velocity along the start heading
};

/// Limits of a healthy body.
struct HealthLimits {
    btVector3 start;          ///< m, the train's centre of mass at the start
    double max_distance;      ///< m
    double max_speed;         ///< m/s
};

/// "" if body b (a "wheel", "car body", "box") is finite, near and slow enough; else why not.
std::string health_problem(const btRigidBody* b, const char* what, const HealthLimits& limits);

}  // namespace snake::detail
