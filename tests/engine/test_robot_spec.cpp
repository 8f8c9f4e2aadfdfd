// Spec defaults (the reference robot of DESIGN.md), validation, and the parameter table.
#include "engine/parameters.hpp"
#include "engine/robot_spec.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using snake::SimSpec;

namespace {
bool mentions(const std::vector<std::string>& errors, const std::string& what) {
    return std::any_of(errors.begin(), errors.end(), [&](const std::string& e) { return e.rfind(what, 0) == 0; });
}
}  // namespace

TEST_CASE("defaults are the reference robot of the original simulation", "[spec]") {
    const SimSpec s;
    CHECK(s.cars == 5);
    CHECK(s.car.body_radius == 0.08);
    CHECK(s.car.body_height == 0.06);
    CHECK(s.car.body_mass == 1.0);
    CHECK(s.car.wheel_radius == 0.04);
    CHECK(s.car.wheel_width == 0.01);
    CHECK(s.car.wheel_mass == 0.1);
    CHECK(s.joint.yaw_limit == Approx(M_PI / 4));
    CHECK(s.joint.stiffness == 1.0);
    CHECK(s.joint.damping == 0.005);
    CHECK(s.controller.tau == 0.05);
    CHECK(s.controller.wheel_friction == 0.002);
    CHECK(s.controller.phi0 == Approx(-M_PI / 3));
    CHECK(s.controller.x0 == 0.0);
    CHECK(s.arena.friction == 0.64);
    CHECK(s.arena.contact_stiffness == 2000.0);
    CHECK(s.arena.contact_damping == 25.0);
    CHECK(s.arena.gravity == 9.8);
    CHECK(s.numerics.dt == 0.001);
    CHECK(s.numerics.control_every == 1);
    CHECK(s.numerics.record_rate == 100.0);
    CHECK(s.validate().empty());
}

TEST_CASE("validation names every bad field", "[spec]") {
    SimSpec s;
    s.cars = 0;
    s.car.body_mass = -1;
    s.arena.slope = 1.5;
    s.controller.tau = 0;
    s.numerics.transient = s.numerics.duration;
    const auto e = s.validate();
    CHECK(mentions(e, "cars:"));
    CHECK(mentions(e, "body_mass:"));
    CHECK(mentions(e, "slope:"));
    CHECK(mentions(e, "tau:"));
    CHECK(mentions(e, "transient:"));
    CHECK(e.size() == 5);
}

TEST_CASE("a car must stand on its wheels and per-car lists must match the train", "[spec]") {
    SimSpec s;
    s.car.body_height = 0.09;  // half height 0.045 > wheel radius 0.04
    CHECK(mentions(s.validate(), "body_height:"));
    SimSpec h;
    h.per_car.assign(3, h.car);  // 5 cars, 3 entries
    CHECK(mentions(h.validate(), "per_car:"));
    h.per_car.assign(5, h.car);
    h.per_car[2].k = -1;
    CHECK(mentions(h.validate(), "car[2].k:"));
    h.per_car[2].k = 0.3;
    CHECK(h.validate().empty());
    CHECK(h.car_at(2).k == 0.3);
}

TEST_CASE("the parameter table reads and writes every field it names", "[spec]") {
    for (const snake::ParamInfo& p : snake::parameter_table()) {
        SimSpec s;
        const double v = p.kind == snake::ParamInfo::Kind::flag ? 1.0 : std::min(p.hi, std::max(p.lo, 0.0) + 1.0);
        p.set(s, v);
        INFO(p.name);
        CHECK(p.get(s) == v);
        CHECK(snake::find_parameter(p.name) == &p);
        CHECK(snake::check_parameter(p, p.get(SimSpec{})).empty());
    }
    CHECK(snake::find_parameter("no_such_parameter") == nullptr);
}

TEST_CASE("check_parameter says what is expected", "[spec]") {
    const auto* cars = snake::find_parameter("cars");
    REQUIRE(cars);
    CHECK(snake::check_parameter(*cars, 2.5).find("whole number") != std::string::npos);
    CHECK(snake::check_parameter(*cars, 0).find("got 0") != std::string::npos);
    const auto* tau = snake::find_parameter("tau");
    CHECK(snake::check_parameter(*tau, 0).find("> 0") != std::string::npos);
    CHECK(!snake::check_parameter(*tau, std::nan("")).empty());
}
