#include "engine/robot_spec.hpp"

#include "engine/parameters.hpp"

#include <cmath>
#include <sstream>

namespace snake {

const CarSpec& SimSpec::car_at(int i) const {
    return per_car.empty() ? car : per_car.at(static_cast<size_t>(i));
}

namespace {

class Checker {
public:
    explicit Checker(std::vector<std::string>& out) : out_(out) {}
    void finite(const std::string& name, double v) {
        if (!std::isfinite(v)) add(name, "must be a finite number, got " + str(v));
    }
    void positive(const std::string& name, double v) {
        if (!(std::isfinite(v) && v > 0)) add(name, "must be > 0, got " + str(v));
    }
    void add(const std::string& name, const std::string& what) { out_.push_back(name + ": " + what); }

private:
    static std::string str(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
    std::vector<std::string>& out_;
};

const char* const kCarParams[] = {"k", "body_radius", "body_height", "body_mass", "wheel_radius", "wheel_width",
                                  "wheel_mass"};

void check_car_shape(Checker& c, const std::string& p, const CarSpec& car) {
    if (car.body_height / 2 >= car.wheel_radius)
        c.add(p + "body_height", "must be < 2 x wheel_radius so that the car stands on its wheels");
}

}  // namespace

std::vector<std::string> SimSpec::validate() const {
    std::vector<std::string> errors;
    Checker c(errors);
    for (const ParamInfo& p : parameter_table()) {
        const std::string why = check_parameter(p, p.get(*this));
        if (!why.empty()) c.add(p.name, why);
    }
    check_car_shape(c, "", car);
    if (!per_car.empty()) {
        if (static_cast<int>(per_car.size()) != cars)
            c.add("per_car", "needs one entry per car (" + std::to_string(cars) + "), got " +
                                 std::to_string(per_car.size()));
        for (size_t i = 0; i < per_car.size(); ++i) {
            SimSpec one = *this;
            one.car = per_car[i];
            const std::string prefix = "car[" + std::to_string(i) + "].";
            for (const char* name : kCarParams) {
                const ParamInfo* p = find_parameter(name);
                const std::string why = check_parameter(*p, p->get(one));
                if (!why.empty()) c.add(prefix + name, why);
            }
            check_car_shape(c, prefix, per_car[i]);
        }
    }
    for (size_t i = 0; i < arena.walls.size(); ++i) {
        const auto& w = arena.walls[i];
        const std::string p = "wall[" + std::to_string(i) + "].";
        c.finite(p + "x", w.x);
        c.finite(p + "y", w.y);
        c.finite(p + "angle", w.angle);
        c.positive(p + "length", w.length);
        c.positive(p + "thickness", w.thickness);
        c.positive(p + "height", w.height);
    }
    for (size_t i = 0; i < arena.boxes.size(); ++i) {
        const auto& b = arena.boxes[i];
        const std::string p = "box[" + std::to_string(i) + "].";
        c.finite(p + "x", b.x);
        c.finite(p + "y", b.y);
        c.finite(p + "angle", b.angle);
        c.positive(p + "size_x", b.size_x);
        c.positive(p + "size_y", b.size_y);
        c.positive(p + "size_z", b.size_z);
        c.positive(p + "mass", b.mass);
    }
    if (numerics.record_rate * numerics.dt > 1.001)
        c.add("record_rate", "must be <= 1/dt (one sample per physics step at most)");
    if (numerics.transient >= numerics.duration) c.add("transient", "must be shorter than duration");
    return errors;
}

}  // namespace snake
