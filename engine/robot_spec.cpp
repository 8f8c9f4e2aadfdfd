#include "engine/robot_spec.hpp"

#include "base/memory_limit.hpp"
#include "engine/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace snake {

const CarList* SimSpec::car_list(const std::string& field) const {
    for (const CarList& l : per_car)
        if (l.field == field) return &l;
    return nullptr;
}

CarSpec SimSpec::car_at(int i) const {
    CarSpec c = car;
    for (const CarList& l : per_car) {
        const ParamInfo* f = find_car_field(l.field);
        if (f && i >= 0 && static_cast<std::size_t>(i) < l.values.size()) c.*(f->car_field) = l.values[static_cast<std::size_t>(i)];
    }
    return c;
}

namespace {

void check_car_shape(std::vector<SpecError>& out, const std::string& prefix, const CarSpec& car) {
    if (car.body_height / 2 >= car.wheel_radius)
        out.push_back({prefix + "body_height", "must be < 2 x wheel_radius so that the car stands on its wheels"});
}

template <class Object>
void check_objects(std::vector<SpecError>& out, const char* what, const std::vector<Object>& objects,
                   const std::vector<FieldInfo<Object>>& fields) {
    for (std::size_t i = 0; i < objects.size(); ++i)
        for (const auto& f : fields) {
            const std::string why = check_range(f.range, objects[i].*(f.member));
            if (!why.empty()) out.push_back({std::string(what) + "[" + std::to_string(i) + "]." + f.name, why});
        }
}

}  // namespace

std::vector<SpecError> SimSpec::validate() const {
    std::vector<SpecError> errors;
    for (const ParamInfo& p : parameter_table()) {
        const std::string why = check_parameter(p, p.get(*this));
        if (!why.empty()) errors.push_back({p.name, why});
    }
    std::set<std::string> listed;
    for (const CarList& l : per_car) {
        const ParamInfo* f = find_car_field(l.field);
        const std::string key = "car_" + l.field;
        if (!f) {
            errors.push_back({key, "is not a car field (per-car lists exist for k, body_radius, body_height, "
                                   "body_mass, wheel_radius, wheel_width, wheel_mass)"});
            continue;
        }
        if (!listed.insert(l.field).second) errors.push_back({key, "is given twice"});
        if (static_cast<int>(l.values.size()) != cars)
            errors.push_back({key, "needs one value per car (" + std::to_string(cars) + "), got " +
                                       std::to_string(l.values.size())});
        for (std::size_t i = 0; i < l.values.size(); ++i) {
            const std::string why = check_parameter(*f, l.values[i]);
            if (!why.empty()) errors.push_back({key + "[" + std::to_string(i) + "]", why});
        }
    }
    if (per_car.empty()) {
        check_car_shape(errors, "", car);
    } else {
        for (int i = 0; i < cars && i < 100000; ++i) {
            const std::size_t before = errors.size();
            check_car_shape(errors, "car[" + std::to_string(i) + "].", car_at(i));
            if (errors.size() > before) break;  // one car says it
        }
    }
    check_objects(errors, "wall", arena.walls, wall_fields());
    check_objects(errors, "box", arena.boxes, box_fields());
    check_objects(errors, "ramp", arena.ramps, ramp_fields());
    if (numerics.record_rate * numerics.dt > 1.001)
        errors.push_back({"record_rate", "must be <= 1/dt (one sample per physics step at most)"});
    if (numerics.transient >= numerics.duration) errors.push_back({"transient", "must be shorter than duration"});
    const double limit = static_cast<double>(memory_limit_bytes());
    if (record_bytes() > limit) {
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "the run's record takes about %.3g GB (%.3g samples at record_rate, three copies while it is "
                      "written), more than this machine's limit of %.3g GB (half its memory); shorten duration or "
                      "lower record_rate",
                      record_bytes() / 1e9, numerics.duration * numerics.record_rate, limit / 1e9);
        errors.push_back({"duration", buf});
    }
    return errors;
}

double SimSpec::record_bytes() const {
    const double samples = std::floor(numerics.duration * numerics.record_rate) + 1;
    const double n = cars, wheels = 2 * n, joints = std::max(0.0, n - 1);
    // t, omega, phi, x, head and tail pose, centre of mass, joint yaw and pitch, v_slope,
    // every car's pose and every box's (sweeps/file/run_to_h5.cpp)
    const double columns = 1 + 3 * wheels + 4 + 4 + 3 + 2 * joints + 1 + 3 * n + 3 * static_cast<double>(arena.boxes.size());
    return 3 * 8 * samples * columns;
}

}  // namespace snake
