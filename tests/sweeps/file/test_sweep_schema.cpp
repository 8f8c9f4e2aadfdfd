// sweeps/file/sweep_schema.hpp: the sweep file's schema round trip (every field written is read
// back), the label field table, columns by name, /grid, and a committed file of format 1
// (tests/data/sweep_format1.h5, made by snakesweep 0.1.0) read as today's.
#include "sweeps/file/sweep_schema.hpp"

#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/file/run_to_h5.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

namespace {

using snake::out::Array;

const std::string kFormat1 = SNAKESWEEP_SOURCE_DIR "/tests/data/sweep_format1.h5";

const Array* find(const std::vector<Array>& arrays, const std::string& name) {
    for (const Array& a : arrays)
        if (a.name == name) return &a;
    return nullptr;
}

snake::SimSpec arena_spec() {
    snake::SimSpec s;
    s.cars = 3;
    s.numerics.duration = 0.5;
    s.numerics.transient = 0.1;
    s.numerics.record_rate = 20;
    s.arena.walls.push_back({});
    s.arena.walls.back().x = 1.5;
    s.arena.walls.back().angle = 0.25;
    s.arena.boxes.push_back({});
    s.arena.boxes.back().x = -0.75;
    s.arena.boxes.back().mass = 0.125;
    s.arena.ramps.push_back({});
    s.arena.ramps.back().grade = 0.0625;
    s.per_car.push_back({"body_mass", {0.25, 0.3, 0.35}});
    return s;
}

}  // namespace

TEST_CASE("every table of a run written in format 2 reads back field by field", "[schema]") {
    const snake::SimSpec spec = arena_spec();
    snake::Simulation sim(spec);
    const snake::RunRecord rec = sim.run();
    const snake::out::RunData run = snake::to_run_data(0, spec, rec);
    const std::string path = snake_test::tmp("schema_tables.h5");
    std::remove(path.c_str());
    snake::write_whole_file(path, "snakesweep simulate (test)", {run}, {snake::to_summary_row(0, spec, rec)});
    const snake::out::H5File f = snake::open_sweep_file(path, false);
    CHECK(std::get<std::int64_t>(f.root_attrs().at("format_version")) == snake::out::kFormatVersion);
    const auto tables = snake::read_run_tables(f, 0, f.attrs(snake::run_path(0)));
    for (const std::string& name : snake::run_table_names()) {
        INFO(name);
        const Array* wrote = find(run.arrays, name);
        const Array* read = find(tables, name);
        REQUIRE(wrote);
        REQUIRE(read);
        CHECK(read->rows == wrote->rows);
        CHECK(read->cols == wrote->cols);
        CHECK(read->data == wrote->data);
        CHECK(read->column_names == wrote->column_names);
    }
    // the fields are the parameter table's, in its order
    const Array& walls = *find(tables, "walls");
    REQUIRE(walls.column_names.size() == snake::wall_fields().size());
    CHECK(walls.column_names[0] == "x");
    CHECK(walls.data[0] == 1.5);
    const Array& cars = *find(tables, "cars");
    CHECK(cars.rows == 3);
    std::size_t mass = cars.column_names.size();
    for (std::size_t c = 0; c < cars.column_names.size(); ++c)
        if (cars.column_names[c] == "body_mass") mass = c;
    REQUIRE(mass < cars.cols);
    CHECK(cars.data[0 * cars.cols + mass] == 0.25);
    CHECK(cars.data[2 * cars.cols + mass] == 0.35);
    // no text copy of them is written any more (format 2)
    const snake::out::Attrs a = f.attrs(snake::run_path(0));
    for (const char* gone : {"walls", "walls_format", "boxes", "ramps", "car_body_mass"}) CHECK(a.count(gone) == 0);
    // and the run still reads back to its data hash
    CHECK(snake::verify_run_record(f, 0).empty());
}

TEST_CASE("the label columns and a row's values come from one table", "[schema]") {
    const auto& fields = snake::label_fields();
    const auto& cols = snake::label_columns();
    REQUIRE(fields.size() == cols.size());
    std::set<std::string> names;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        INFO(fields[i].name);
        CHECK(cols[i].name == fields[i].name);
        CHECK(cols[i].type == fields[i].type);
        CHECK(!cols[i].description.empty());
        // exactly one member, of the column's type
        const int members = (fields[i].text != nullptr) + (fields[i].number != nullptr) + (fields[i].integer != nullptr);
        CHECK(members == 1);
        CHECK((fields[i].text != nullptr) == (fields[i].type == snake::out::Column::Type::str));
        CHECK(snake::is_label_column(fields[i].name));
        names.insert(fields[i].name);
    }
    CHECK(names.size() == fields.size());
    CHECK(!snake::is_label_column("mean_omega"));
    snake::LabelValues v;
    v.label = "meandering";
    v.swing_freq = 0.3;
    v.mv_coordinates = 7;
    snake::out::Row row = {std::int64_t{5}};
    snake::append_label_values(row, v);
    std::vector<snake::out::Column> all = {{"run_id", snake::out::Column::Type::i64, "", ""}};
    all.insert(all.end(), cols.begin(), cols.end());
    const snake::SummaryTable t("x.h5", all, {row});
    CHECK(t.run_id(0) == 5);
    CHECK(t.text(0, t.column("label")) == "meandering");
    CHECK(t.number(0, t.column("swing_freq")) == 0.3);
    CHECK(std::isnan(t.number(0, t.column("lyapunov"))));
    CHECK(t.number(0, t.column("mv_coordinates")) == 7);
    CHECK(t.text(0, t.column("chaos_evidence")) == "data");
    // every field of summary_fields says who writes it
    for (const snake::SummaryField& s : snake::summary_fields())
        CHECK((std::string(s.writer) == "run" || std::string(s.writer) == "classify"));
}

TEST_CASE("a missing column is an error naming the file and the column", "[schema]") {
    const snake::SummaryTable t("sweep.h5", {{"run_id", snake::out::Column::Type::i64, "", ""}}, {});
    CHECK_FALSE(t.has("status"));
    CHECK_THROWS_WITH(t.column("status"), Catch::Contains("sweep.h5: /summary: no column 'status'"));
    CHECK_THROWS_WITH(t.column("label"), Catch::Contains("snakesweep classify sweep.h5"));
    CHECK_THROWS_WITH(snake::SummaryTable("bad.h5", {}, {}), Catch::Contains("bad.h5: /summary: no column 'run_id'"));
}

TEST_CASE("a sweep's grid is stored as arrays and read back", "[schema]") {
    const std::string path = snake_test::tmp("schema_grid.h5");
    std::remove(path.c_str());
    const snake::SweepConfig c = snake::parse_config("[fixed]\nduration = 1\n[vary]\nk = [0.5, 1, 4]\na = [1, 2]\n", "g.toml");
    snake::SweepGrid g = snake::sweep_grid_of(c);
    g.cells = {{0, 2, 0, 1}, {1, 2, 0, 0}};
    g.cell_axes = {"k", "a"};
    {
        snake::out::H5File f = snake::out::H5File::create(path, snake::sweep_root_attributes(c, 0, 1), snake::summary_columns());
        snake::write_sweep_grid(f, g);
        f.flush();
    }
    const snake::out::H5File f = snake::open_sweep_file(path, false);
    const snake::SweepGrid r = snake::read_sweep_grid(f);
    REQUIRE(r.axes.size() == 2);
    CHECK(r.axes[0].first == "k");
    CHECK(r.axes[0].second == std::vector<double>{0.5, 1, 4});
    CHECK(r.axes[1].first == "a");
    CHECK(*r.values("a") == std::vector<double>{1, 2});
    CHECK(r.values("slope") == nullptr);
    CHECK(r.cells == g.cells);
    CHECK(r.cell_axes == g.cell_axes);
}

TEST_CASE("a file of format 1 reads as today's: its arena, cars, grid and labels", "[schema][format1]") {
    const snake::out::H5File f = snake::open_sweep_file(kFormat1, false);
    const snake::SweepInfo info = snake::read_sweep_info(f);
    CHECK(info.format_version == 1);
    CHECK(info.finished == 4);
    CHECK(info.labelled);
    const snake::SummaryTable t = snake::SummaryTable::read(f);
    REQUIRE(t.size() == 4);
    CHECK(t.text(0, t.column("label")) == "stationary");
    const std::int64_t id = t.run_id(0);
    const auto tables = snake::read_run_tables(f, id, f.attrs(snake::run_path(id)));
    const Array* walls = find(tables, "walls");
    const Array* boxes = find(tables, "boxes");
    const Array* cars = find(tables, "cars");
    REQUIRE(walls);
    REQUIRE(boxes);
    REQUIRE(cars);
    CHECK(find(tables, "ramps") == nullptr);  // the fixture has none
    CHECK(walls->rows == 1);
    CHECK(walls->data == std::vector<double>{2, 0, 1, 1.5707963, 0.05, 0.2});
    CHECK(boxes->data == std::vector<double>{-1, 0.5, 0, 0.1, 0.1, 0.1, 0.2});
    REQUIRE(cars->rows == 2);
    std::size_t mass = 0;
    for (std::size_t c = 0; c < cars->column_names.size(); ++c)
        if (cars->column_names[c] == "body_mass") mass = c;
    CHECK(cars->data[mass] == 0.3);
    CHECK(cars->data[cars->cols + mass] == 0.35);
    const snake::SweepGrid g = snake::read_sweep_grid(f);
    REQUIRE(g.values("a"));
    CHECK(*g.values("a") == std::vector<double>{0.75, 1, 1.5});
    CHECK(*g.values("k") == std::vector<double>{0.5, 2, 4});
    CHECK(g.cell_axes == std::vector<std::string>{"a", "k"});
    CHECK(g.cells == std::vector<std::array<std::int64_t, 4>>{{0, 2, 0, 2}});
    // readable, not resumable: runs of format 2 are never added to it
    // (a copy: opening for writing is not done on the committed file)
    const std::string copy = snake_test::tmp("schema_format1.h5");
    {
        std::ifstream in(kFormat1, std::ios::binary);
        std::ofstream out(copy, std::ios::binary | std::ios::trunc);
        out << in.rdbuf();
    }
    const snake::SweepConfig c = snake::load_config(SNAKESWEEP_SOURCE_DIR "/tests/data/sweep_format1.toml");
    CHECK_THROWS_WITH(snake::open_to_resume(copy, c, 0, 1), Catch::Contains("a file of format 1"));
}
