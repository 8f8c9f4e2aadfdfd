// Spec defaults (the reference robot of docs/model.md), validation, and the parameter table.
#include "engine/parameters.hpp"
#include "engine/robot_spec.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using snake::SimSpec;

namespace {
bool mentions(const std::vector<snake::SpecError>& errors, const std::string& what) {
    return std::any_of(errors.begin(), errors.end(), [&](const snake::SpecError& e) { return e.text().rfind(what, 0) == 0; });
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
    CHECK(s.numerics.dt == 0.002);  // the original steps 1 ms; the 2 ms step is as faithful (docs/validation/fidelity.md)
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
    h.per_car.push_back({"k", {2, 2, 2}});  // 5 cars, 3 entries
    CHECK(mentions(h.validate(), "car_k: needs one value per car (5), got 3"));
    h.per_car[0].values = {2, 2, -1, 2, 2};
    CHECK(mentions(h.validate(), "car_k[2]:"));
    h.per_car[0].values = {2, 2, 0.3, 2, 2};
    CHECK(h.validate().empty());
    CHECK(h.car_at(2).k == 0.3);
    CHECK(h.car_at(2).wheel_radius == h.car.wheel_radius);  // other fields: the shared value
    h.car.wheel_mass = 0.2;                                  // a change of the shared spec reaches every car
    CHECK(h.car_at(2).wheel_mass == 0.2);
    h.per_car.push_back({"k", {1, 1, 1, 1, 1}});
    CHECK(mentions(h.validate(), "car_k: is given twice"));
    h.per_car.pop_back();
    h.per_car.push_back({"colour", {1, 1, 1, 1, 1}});
    CHECK(mentions(h.validate(), "car_colour: is not a car field"));
    h.per_car.pop_back();
    h.per_car.push_back({"body_height", {0.06, 0.06, 0.09, 0.06, 0.06}});
    CHECK(mentions(h.validate(), "car[2].body_height:"));
}

TEST_CASE("car_at decides every field of every car from one place", "[spec]") {
    SimSpec s;
    s.cars = 3;
    for (const snake::ParamInfo* f : snake::car_fields()) {
        INFO(f->name);
        SimSpec t = s;
        const double shared = f->get(t);
        t.per_car.push_back({f->name, {shared, shared * 0.9, shared}});
        CHECK(t.car_at(0).*(f->car_field) == shared);
        CHECK(t.car_at(1).*(f->car_field) == shared * 0.9);
        CHECK(std::isnan(snake::used_value(*f, t)));
        t.per_car.back().values[1] = shared;
        CHECK(snake::used_value(*f, t) == shared);
    }
    CHECK(snake::car_fields().size() == 7);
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
