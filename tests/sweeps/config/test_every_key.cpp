// The guard against values that silently do nothing: for every key of the parameter table,
// every per-car list and every field of a wall and a box, two runs that differ only in that
// value must differ in their records (or in their statistics, for the statistics window),
// and /summary and the run's attributes must hold the value the physics used. Keys that
// cannot change a healthy run are marked affects_record = false in the table.
#include "base/format.hpp"
#include "engine/parameters.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/run/finished_run.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

using snake::FinishedRun;
using snake::ParamInfo;

namespace {

/// The run's table `name` (walls, boxes, ramps, cars: sweeps/file/sweep_schema.hpp) as one
/// text line of its values, rows by ';' (empty where the run has none).
std::string table_text(const FinishedRun& r, const std::string& name) {
    for (const snake::out::Array& a : r.data.arrays)
        if (a.name == name) {
            std::string s;
            for (std::size_t i = 0; i < a.data.size(); ++i)
                s += (i == 0 ? "" : i % a.cols == 0 ? ";" : ",") + snake::exact(a.data[i]);
            return s;
        }
    return {};
}

/// Column `field` of the run's cars table, head first, as "v0,v1,...".
std::string car_column(const FinishedRun& r, const std::string& field) {
    for (const snake::out::Array& a : r.data.arrays)
        if (a.name == "cars")
            for (std::size_t c = 0; c < a.column_names.size(); ++c)
                if (a.column_names[c] == field) {
                    std::string s;
                    for (std::size_t i = 0; i < a.rows; ++i) s += (i ? "," : "") + snake::exact(a.data[i * a.cols + c]);
                    return s;
                }
    return "(no cars table)";
}

// A short run in which every parameter shows: 2 cars driving, 1.5 s, a slope, stats from 1 s.
const std::map<std::string, double> kFixed = {{"cars", 2}, {"k", 3}, {"duration", 1.5}, {"transient", 1}, {"slope", 0.05}};

/// [fixed] with every base value but `except`.
std::string fixed_without(const std::string& except) {
    std::string s = "[fixed]\n";
    for (const auto& [k, v] : kFixed)
        if (k != except) s += k + " = " + snake::exact(v) + "\n";
    return s;
}
const std::string kBase = fixed_without("");

// A second value for every key (the first is the base above or the default).
const std::map<std::string, double> kOther = {
    {"cars", 3},          {"k", 1.5},           {"a", 1.6},          {"tau", 0.1},           {"wheel_friction", 0.05},
    {"phi0", -0.7},       {"x0", 0.4},          {"reverse", 1},      {"body_radius", 0.07},  {"body_height", 0.05},
    {"body_mass", 2},     {"wheel_radius", 0.05}, {"wheel_width", 0.02}, {"wheel_mass", 0.3}, {"yaw_limit", 0.0},
    {"joint_stiffness", 5}, {"joint_damping", 0.5}, {"joint_erp", 0.1}, {"joint_cfm", 0.01}, {"gravity", 5},  {"slope", -0.1},        {"heading", 1},
    {"friction", 0.05},   {"contact_stiffness", 500}, {"contact_damping", 5}, {"contact_slip", 0.002}, {"contact_layer", 0.003}, {"dt", 0.001}, {"control_every", 3},
    {"solver_iterations", 4}, {"warm_start", 0.5}, {"duration", 1.2}, {"record_rate", 50}, {"transient", 0.5}, {"max_distance", 50},
    {"max_speed", 50},    {"seed", 3},          {"early_stop", 0},
};

double summary_number(const FinishedRun& r, std::size_t column) { return std::get<double>(r.row.at(column)); }

bool same_record(const FinishedRun& a, const FinishedRun& b) {
    const auto ha = std::get<std::string>(a.data.attrs.at("record_hash"));
    const auto hb = std::get<std::string>(b.data.attrs.at("record_hash"));
    const double sa = std::get<double>(a.data.attrs.at("stats.mean_abs_omega"));
    const double sb = std::get<double>(b.data.attrs.at("stats.mean_abs_omega"));
    return ha == hb && sa == sb;
}

}  // namespace

TEST_CASE("every key of the parameter table changes the run it is swept in", "[sweeps][every_key]") {
    const auto& table = snake::parameter_table();
    REQUIRE(kOther.size() == table.size());  // a new parameter needs a second value here
    for (std::size_t i = 0; i < table.size(); ++i) {
        const ParamInfo& p = table[i];
        INFO("key " << p.name);
        const double first = p.get(snake::parse_config(kBase, "b").run_spec(0));
        const auto c = snake::parse_config(fixed_without(p.name) + "[vary]\n" + p.name + " = [" + snake::exact(first) +
                                               ", " + snake::exact(kOther.at(p.name)) + "]\n",
                                           "every_key.toml");
        REQUIRE(c.run_count() == 2);
        const FinishedRun a = snake::simulate_run(c, 0), b = snake::simulate_run(c, 1);
        REQUIRE(std::get<std::string>(a.data.attrs.at("status")) == "ok");
        REQUIRE(std::get<std::string>(b.data.attrs.at("status")) == "ok");
        // the record says what was simulated: summary column 1 + i is parameter i
        CHECK(summary_number(b, 1 + i) == kOther.at(p.name));
        CHECK(std::get<double>(b.data.attrs.at(p.name)) == kOther.at(p.name));
        // early_stop changes only a run that settles before its end, which a run of 1.2 s
        // cannot (its blocks are 10 s): test_early_stop.cpp shows it shortening one
        if (p.affects_record && std::string(p.name) != "early_stop") CHECK_FALSE(same_record(a, b));
        else CHECK(same_record(a, b));
    }
}

TEST_CASE("every per-car list reaches the physics and the record", "[sweeps][every_key][per_car]") {
    for (const ParamInfo* f : snake::car_fields()) {
        INFO("car field " << f->name);
        const double base = f->get(snake::parse_config(kBase, "b").run_spec(0));
        const double other = kOther.at(f->name);
        const std::string key = snake::car_list_key(*f);
        const std::string fixed = fixed_without(f->name);
        const auto uniform = snake::parse_config(fixed + key + " = [" + snake::exact(base) + ", " + snake::exact(base) + "]\n", "u.toml");
        const auto mixed = snake::parse_config(fixed + key + " = [" + snake::exact(base) + ", " + snake::exact(other) + "]\n", "m.toml");
        const auto plain = snake::parse_config(kBase, "p.toml");
        const FinishedRun u = snake::simulate_run(uniform, 0), m = snake::simulate_run(mixed, 0), p = snake::simulate_run(plain, 0);
        CHECK(same_record(u, p));   // a list of the shared value is the shared value
        CHECK_FALSE(same_record(m, p));
        CHECK(car_column(m, f->name) == snake::exact(base) + "," + snake::exact(other));
        CHECK(std::isnan(std::get<double>(m.data.attrs.at(f->name))));  // the cars differ: no single value
        CHECK(std::get<double>(u.data.attrs.at(f->name)) == base);
    }
}

TEST_CASE("a swept k with a per-car radius list: k = 0 stays at rest and the record says k = 0", "[sweeps][per_car]") {
    const auto c = snake::parse_config(R"(
[fixed]
cars = 3
duration = 3
transient = 2
car_wheel_radius = [0.04, 0.04, 0.04]
[vary]
k = [0.0, 2.0]
)",
                                       "bug.toml");
    const FinishedRun still = snake::simulate_run(c, 0), moving = snake::simulate_run(c, 1);
    CHECK(std::get<double>(still.data.attrs.at("stats.mean_abs_omega")) < 0.5);
    CHECK(std::get<double>(moving.data.attrs.at("stats.mean_abs_omega")) > 5.0);
    CHECK(std::get<double>(still.data.attrs.at("k")) == 0.0);
    CHECK(car_column(still, "k") == "0,0,0");
    CHECK(car_column(moving, "k") == "2,2,2");
}

TEST_CASE("every field of a wall and of a box and of a ramp reaches the physics and the record", "[sweeps][every_key][arena]") {
    // The train drives (+x) into a wall 1 m ahead (without the box) and into a box just
    // ahead (without the wall); moving any field of either changes the run.
    const std::string wall = "[[walls]]\nx = 1.2\ny = 0\nlength = 2\nangle = 1.5707963267948966\nthickness = 0.3\nheight = 1\n";
    const std::string box = "[[boxes]]\nx = 0.35\ny = 0.05\nangle = 0.3\nsize_x = 0.2\nsize_y = 0.4\nsize_z = 0.2\nmass = 0.3\n";
    const std::string base = std::string("[fixed]\ncars = 2\nk = 3\nduration = 4\ntransient = 1\n");
    const FinishedRun ref_wall = snake::simulate_run(snake::parse_config(base + wall, "w0.toml"), 0);
    const FinishedRun ref_box = snake::simulate_run(snake::parse_config(base + box, "b0.toml"), 0);
    const FinishedRun both = snake::simulate_run(snake::parse_config(base + wall + box, "wb.toml"), 0);
    CHECK(table_text(both, "walls") == "1.2,0,2,1.5707963267948966,0.3,1");
    CHECK(table_text(both, "boxes") == "0.35,0.05,0.3,0.2,0.4,0.2,0.3");
    CHECK(table_text(ref_wall, "boxes").empty());
    // Each field in turn: its line of the object's table replaced by another value.
    auto each_field = [&](const auto& fields, const std::string& object, const std::map<std::string, std::string>& changes,
                          const FinishedRun& ref, const char* what) {
        for (const auto& f : fields) {
            INFO(what << " field " << f.name);
            std::string o = object;
            const auto at = o.find("\n" + std::string(f.name) + " = ") + 1;
            o.replace(at, o.find('\n', at) - at, changes.at(f.name));
            CHECK_FALSE(same_record(snake::simulate_run(snake::parse_config(base + o, "o.toml"), 0), ref));
        }
    };
    each_field(snake::wall_fields(), wall,
               {{"x", "x = 1.4"}, {"y", "y = 1.3"}, {"length", "length = 0.15"}, {"angle", "angle = 0.7"},
                {"thickness", "thickness = 0.05"}, {"height", "height = 0.01"}},
               ref_wall, "wall");
    each_field(snake::box_fields(), box,
               {{"x", "x = 0.45"}, {"y", "y = -0.3"}, {"angle", "angle = 1.2"}, {"size_x", "size_x = 0.1"},
                {"size_y", "size_y = 0.2"}, {"size_z", "size_z = 0.1"}, {"mass", "mass = 3"}},
               ref_box, "box");
    // A ramp rising ahead of the train, its foot line turned (so that x and y both move it).
    const std::string ramp = "[[ramps]]\nx = 0.2\ny = 0\nangle = 0.3\ngrade = 0.3\n";
    const FinishedRun ref_ramp = snake::simulate_run(snake::parse_config(base + ramp, "r0.toml"), 0);
    CHECK(table_text(ref_ramp, "ramps") == "0.2,0,0.3,0.3");
    for (const snake::out::Array& t : ref_ramp.data.arrays)  // the table's fields and units (format 2)
        if (t.name == "ramps") {
            CHECK(t.column_names == std::vector<std::string>{"x", "y", "angle", "grade"});
            CHECK(t.units == "m,m,rad,1");
        }
    CHECK(table_text(both, "ramps").empty());
    each_field(snake::ramp_fields(), ramp, {{"x", "x = 0.3"}, {"y", "y = 1"}, {"angle", "angle = 0.6"}, {"grade", "grade = 0.1"}},
               ref_ramp, "ramp");
}
