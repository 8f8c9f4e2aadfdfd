// The HDF5 writer and reader: runs, attributes, the summary table, atomic output.
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "tests/test_tmp.hpp"

#include <cstdio>
#include <fstream>
#include <sys/stat.h>

using namespace snake::out;

namespace {
using snake_test::tmp;
using snake_test::exists;
std::vector<Column> columns() {
    return {{"run_id", Column::Type::i64, "", "the run"}, {"k", Column::Type::f64, "N", "rod constant"}, {"status", Column::Type::str, "", "how it ended"}};
}
}  // namespace

TEST_CASE("a run's arrays and attributes read back as written", "[output]") {
    const std::string path = tmp("roundtrip.h5");
    {
        H5File f = H5File::create(path, {{"config", std::string("k = 2")}}, columns());
        RunData run;
        run.id = "000007";
        Array omega;
        omega.name = "omega";
        omega.rows = 3;
        omega.cols = 2;
        omega.data = {1.5, -2.25, 3.0, 4.0, 5.0, 6.125};
        omega.float32 = true;
        omega.units = "rad/s";
        omega.column_names = {"left", "right"};
        Array t{"t", {0.0, 0.01, 0.02}, 3, 1, false, "s", "time", {}};
        Array empty{"joint_yaw", {}, 3, 0, true, "rad", "", {}};
        run.arrays = {omega, t, empty};
        run.attrs = {{"k", 2.0}, {"cars", std::int64_t{5}}, {"status", std::string("ok")}};
        f.write_run(run);
        CHECK(f.has_run("000007"));
        CHECK(!f.has_run("000008"));
        CHECK_THROWS_AS(f.write_run(run), H5Error);  // a run is written once
    }
    const H5File f = H5File::open(path, false);
    std::size_t rows = 0, cols = 0;
    const auto omega = f.read_array("runs/000007/omega", &rows, &cols);
    CHECK(rows == 3);
    CHECK(cols == 2);
    CHECK(omega == std::vector<double>{1.5, -2.25, 3.0, 4.0, 5.0, 6.125});  // exact in float32
    CHECK(f.read_array("runs/000007/t") == std::vector<double>{0.0, 0.01, 0.02});
    f.read_array("runs/000007/joint_yaw", &rows, &cols);
    CHECK(rows == 3);
    CHECK(cols == 0);
    const Attrs a = f.attrs("runs/000007");
    CHECK(std::get<double>(a.at("k")) == 2.0);
    CHECK(std::get<std::int64_t>(a.at("cars")) == 5);
    CHECK(std::get<std::string>(a.at("status")) == "ok");
    CHECK(std::get<std::string>(f.attrs("runs/000007/omega").at("units")) == "rad/s");
    CHECK(std::get<std::string>(f.attrs("runs/000007/omega").at("columns")) == "left,right");
    const Attrs root = f.root_attrs();
    CHECK(std::get<std::int64_t>(root.at("format_version")) == kFormatVersion);
    CHECK(std::get<std::string>(root.at("config")) == "k = 2");
}

TEST_CASE("the summary table appends rows and keeps its columns and units", "[output]") {
    const std::string path = tmp("summary.h5");
    {
        H5File f = H5File::create(path, {}, columns());
        f.append_summary({{std::int64_t{0}, 0.5, std::string("ok")}});
        f.append_summary({{std::int64_t{1}, 1.0, std::string("diverged")}, {std::int64_t{2}, 5.0, std::string("ok")}});
        CHECK_THROWS_AS(f.append_summary({{std::int64_t{3}, 1.0}}), H5Error);                   // too few values
        CHECK_THROWS_AS(f.append_summary({{0.5, 1.0, std::string("ok")}}), H5Error);           // run_id not integer
    }
    const H5File f = H5File::open(path, false);
    const auto cols = f.summary_columns();
    REQUIRE(cols.size() == 3);
    CHECK(cols[1].name == "k");
    CHECK(cols[1].units == "N");
    CHECK(cols[2].type == Column::Type::str);
    const auto rows = f.read_summary();
    REQUIRE(rows.size() == 3);
    CHECK(std::get<std::int64_t>(rows[2][0]) == 2);
    CHECK(std::get<double>(rows[1][1]) == 1.0);
    CHECK(std::get<std::string>(rows[1][2]) == "diverged");
}

TEST_CASE("opening what is not a snakesweep file fails clearly", "[output]") {
    const std::string junk = tmp("junk.h5");
    std::ofstream(junk) << "not hdf5";
    CHECK_THROWS_WITH(H5File::open(junk, false), Catch::Contains("not an HDF5 file"));
    CHECK_THROWS_AS(H5File::open(tmp("does_not_exist.h5"), false), H5Error);
}

TEST_CASE("a writer that dies without flushing leaves the file as of its last flush", "[output]") {
    const std::string path = tmp("died.h5");
    {
        H5File f = H5File::create(path, {{"config", std::string("x")}}, columns());
        f.append_summary({{std::int64_t{0}, 1.0, std::string("ok")}});
        f.flush();
    }
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {  // writes a run and a row, flushes part of HDF5's cache, then dies
        H5File f = H5File::open(path, true);
        f.append_summary({{std::int64_t{1}, 2.0, std::string("ok")}});
        RunData run;
        run.id = "000001";
        run.arrays = {Array{"t", std::vector<double>(5000, 1.0), 5000, 1, false, "s", "", {}}};
        f.write_run(run);
        std::_Exit(0);  // no flush, no close: as a kill
    }
    int status = 0;
    waitpid(child, &status, 0);
    REQUIRE(WIFEXITED(status));
    const H5File f = H5File::open(path, false);
    CHECK(f.read_summary().size() == 1);
    CHECK_FALSE(f.has_run("000001"));
    CHECK(std::get<std::string>(f.root_attrs().at("config")) == "x");
}

TEST_CASE("a reader keeps its snapshot while the writer goes on and the writer never waits for it", "[output]") {
    const std::string path = tmp("shared.h5");
    {
        H5File w = H5File::create(path, {}, columns());
        w.append_summary({{std::int64_t{0}, 1.0, std::string("ok")}});
    }
    const pid_t child = fork();  // (before the writer opens: the child shares no HDF5 state)
    REQUIRE(child >= 0);
    if (child == 0) {  // a reader that holds the file open for a while
        int rc = 1;
        try {
            const H5File r = H5File::open(path, false);
            rc = r.read_summary().size() == 1 ? 0 : 2;
            usleep(600000);
            rc = rc == 0 && r.read_summary().size() == 1 ? 0 : 3;  // its snapshot stays whole
        } catch (...) {
        }
        std::_Exit(rc);
    }
    usleep(200000);
    H5File w = H5File::open(path, true);
    w.append_summary({{std::int64_t{1}, 2.0, std::string("ok")}});
    w.flush(false);  // a reader has the file: deferred, not waited for
    CHECK(w.flush_deferred());
    int status = 0;
    waitpid(child, &status, 0);
    CHECK(WEXITSTATUS(status) == 0);
    w.flush(false);  // the reader is gone: committed now
    CHECK_FALSE(w.flush_deferred());
    w.close();
    CHECK(H5File::open(path, false).read_summary().size() == 2);
}
