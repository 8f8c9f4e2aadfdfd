#include "engine/run_record.hpp"

#include "base/fnv1a.hpp"

namespace snake {

const char* to_string(RunStatus s) {
    switch (s) {
        case RunStatus::ok: return "ok";
        case RunStatus::diverged: return "diverged";
        case RunStatus::error: return "error";
    }
    return "error";
}

std::uint64_t RunRecord::hash() const {
    Fnv1a h;
    for (const auto* v : {&t, &omega, &phi, &x, &head_pose, &tail_pose, &com, &joint_yaw, &joint_pitch, &v_slope, &pose, &box_pose})
        h.add(v->data(), v->size() * sizeof(double));
    const int st = static_cast<int>(status);
    h.add(&st, sizeof st);
    return h.value();
}

}  // namespace snake
