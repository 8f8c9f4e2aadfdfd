// Test helper: two sweep files hold the same content: every summary row but the wall time,
// the same runs, every dataset of every run bit for bit, the same config hash.
#pragma once

#include "output/h5_file.hpp"
#include "sweeps/config/record_datasets.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

namespace snake_test {

inline void require_same_sweep(const std::string& a, const std::string& b) {
    using snake::out::H5File;
    const H5File fa = H5File::open(a, false), fb = H5File::open(b, false);
    auto ra = fa.read_summary(), rb = fb.read_summary();
    const auto cols = fa.summary_columns();
    REQUIRE(cols.size() == fb.summary_columns().size());
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (cols[c].name == "wall_time")
            for (auto* rows : {&ra, &rb})
                for (auto& r : *rows) r[c] = 0.0;
    // NaN (e.g. model_lyapunov of a run without model tests) compares equal to NaN here
    for (auto* rows : {&ra, &rb})
        for (auto& r : *rows)
            for (auto& cell : r)
                if (const double* v = std::get_if<double>(&cell); v && std::isnan(*v)) cell = std::string("NaN");
    REQUIRE(ra.size() == rb.size());
    CHECK(ra == rb);
    REQUIRE(fa.run_ids() == fb.run_ids());
    for (const std::string& id : fa.run_ids())
        for (const std::string& ds : snake::record_dataset_names()) {  // those the runs keep (the config's record)
            INFO("run " << id << " dataset " << ds);
            REQUIRE(fa.has_run_dataset(id, ds) == fb.has_run_dataset(id, ds));
            if (fa.has_run_dataset(id, ds))
                CHECK(fa.read_array("runs/" + id + "/" + ds) == fb.read_array("runs/" + id + "/" + ds));
        }
    CHECK(snake::out::string_attr(fa.root_attrs(), "config_hash") == snake::out::string_attr(fb.root_attrs(), "config_hash"));
}

}  // namespace snake_test
