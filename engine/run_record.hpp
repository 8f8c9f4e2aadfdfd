// What one simulation records: sampled time series and summary statistics.
// Arrays are row-major, one row per sample; units in the comments.
//
// Errors: plain data and pure functions; they throw nothing but std::bad_alloc.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace snake {

/// ok: ran to the end. diverged: a physical blow-up (non-finite state, a body beyond
/// max_distance or max_speed). error: the run could not be carried out (an exception, e.g. a
/// spec the engine refused); the message says why.
enum class RunStatus { ok, diverged, error };
/// "ok", "diverged", "error".
const char* to_string(RunStatus s);

struct RunStats {
    double mean_omega = 0;      ///< rad/s, mean over wheels and post-transient samples
    double mean_abs_omega = 0;  ///< rad/s, mean of |omega|
    double mean_speed = 0;      ///< m/s, mean planar speed of the train's centre of mass
    double mean_v_forward = 0;  ///< m/s, mean COM velocity along the initial heading
    double mean_v_slope = 0;    ///< m/s, mean COM velocity up the slope (+x), < 0 downhill
    double displacement = 0;    ///< m, planar COM displacement over the statistics window
    double window = 0;          ///< s, length of the statistics window
    double from = 0;            ///< s, its first sample's time (the transient, or later for a run stopped early)
};

struct RunRecord {
    int wheels = 0;                 ///< 2 per car; order: car 0 left, car 0 right, car 1 left, ...
    int joints = 0;                 ///< cars - 1
    std::vector<double> t;          ///< s, T
    std::vector<double> omega;      ///< rad/s, T x wheels, wheel rate relative to its car
    std::vector<double> phi;        ///< rad, T x wheels, unwrapped measured wheel angle
    std::vector<double> x;          ///< 1, T x wheels, membrane potential
    std::vector<double> head_pose;  ///< T x 4: x (m), y (m), z (m), heading (rad, unwrapped)
    std::vector<double> tail_pose;  ///< T x 4, last car
    std::vector<double> com;        ///< T x 3: centre of mass of the train, m
    std::vector<double> joint_yaw;  ///< rad, T x joints (rear car relative to front car)
    std::vector<double> joint_pitch;///< rad, T x joints
    std::vector<double> v_slope;    ///< m/s, T: COM velocity up the slope
    std::vector<double> pose;       ///< T x cars x 3: every car body's x (m), y (m), yaw (rad, wrapped)
    std::vector<double> box_pose;   ///< T x boxes x 3: every movable box's x, y, yaw (empty without boxes)
    RunStatus status = RunStatus::ok;
    std::string message;            ///< why it diverged or failed, empty if ok
    RunStats stats;
    double stopped_at = 0;          ///< s, the time the run ended (its duration unless it diverged or stopped early)
    /// Why it ended there: "duration", "diverged", or "settled: <label>" for a run stopped
    /// early (RunControl); empty for a record no run made.
    std::string stop_reason;
    double wall_seconds = 0;        ///< s of wall-clock time the run took
    double bullet_seconds = 0;      ///< s of that spent in Bullet's stepSimulation (if profiled)

    size_t samples() const { return t.size(); }
    /// FNV-1a over the bit patterns of every recorded number (not the timings).
    std::uint64_t hash() const;
};

}  // namespace snake
