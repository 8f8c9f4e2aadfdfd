// Adaptive phase diagrams (sweeps/run/adaptive.hpp): the refinement plan on known labels, and an
// adaptive sweep end to end against the full grid.
#include "sweeps/run/adaptive.hpp"

#include "base/format.hpp"
#include "output/h5_file.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

using snake::adaptive_plan;

TEST_CASE("the first level takes every stride-th value and the last", "[sweeps][adaptive]") {
    CHECK(snake::coarse_indices(17, 4) == std::vector<std::size_t>{0, 4, 8, 12, 16});
    CHECK(snake::coarse_indices(9, 4) == std::vector<std::size_t>{0, 4, 8});
    CHECK(snake::coarse_indices(10, 4) == std::vector<std::size_t>{0, 4, 8, 9});
    CHECK(snake::coarse_indices(1, 4) == std::vector<std::size_t>{0});
    CHECK(snake::first_cells(17, 9, 2).size() == 4 * 2);
}

TEST_CASE("a straight boundary: every cell it crosses is run at all four corners and far fewer runs", "[sweeps][adaptive]") {
    // a half-plane of labels over a 33 x 17 grid: a cell holds both labels only if its
    // corners differ, so the adaptive plan must resolve every cell the boundary crosses
    const std::size_t na = 33, nb = 17;
    auto label = [](std::size_t i, std::size_t j) { return 0.7 * static_cast<double>(i) + 1.3 * static_cast<double>(j) > 20.5 ? 1 : 0; };
    const auto plan = adaptive_plan(na, nb, 3, label);
    const std::set<std::size_t> on(plan.begin(), plan.end());
    int crossing = 0;
    for (std::size_t i = 0; i + 1 < na; ++i)
        for (std::size_t j = 0; j + 1 < nb; ++j) {
            const int l = label(i, j);
            if (l == label(i + 1, j) && l == label(i, j + 1) && l == label(i + 1, j + 1)) continue;
            ++crossing;
            for (std::size_t id : {i * nb + j, (i + 1) * nb + j, i * nb + j + 1, (i + 1) * nb + j + 1})
                CHECK(on.count(id));
        }
    CHECK(crossing > 20);
    INFO(plan.size() << " of " << na * nb);
    CHECK(plan.size() < na * nb / 2);
    // uniform labels: only the first level
    CHECK(adaptive_plan(na, nb, 3, [](std::size_t, std::size_t) { return 0; }).size() == 5 * 3);
    // refine keeps what it does not split: cells whose corners agree, and cells one step wide
    std::vector<snake::Cell> kept;
    const auto split = snake::refine({{0, 4, 0, 4}, {0, 1, 0, 1}, {4, 8, 0, 4}},
                                     [](std::size_t i, std::size_t) { return i >= 6 ? 1 : 0; }, &kept);
    CHECK(split.size() == 4);
    REQUIRE(kept.size() == 2);
    CHECK((kept[0].i0 == 0 && kept[0].i1 == 4));
    CHECK((kept[1].i0 == 0 && kept[1].i1 == 1));
}

TEST_CASE("an adaptive sweep runs a subset of the full grid whose runs equal the full sweep's", "[sweeps][adaptive]") {
    const std::string grid = "[fixed]\ncars = 1\nduration = 6\ntransient = 3\n[vary]\na = [0.6, 1.0, 1.4]\n"
                             "k = {from = 0.1, to = 1.3, step = 0.3}\n";
    const auto full = snake::parse_config(grid, "full.toml");
    const auto ad = snake::parse_config(grid + "[adaptive]\nlevels = 1\n", "adaptive.toml");
    CHECK(ad.adaptive_levels == 1);
    CHECK(ad.hash != full.hash);
    snake::SweepOptions o;
    o.threads = 2;
    o.progress = false;
    o.force = true;
    o.output = snake_test::tmp("adaptive.h5");
    const auto r = snake::run_adaptive(ad, o);
    REQUIRE(r.last.interrupted == 0);
    REQUIRE_FALSE(r.runs_per_level.empty());
    CHECK(r.full == 15);
    // the totals over every level (what `run` reports), not the final pass's (nothing to run)
    CHECK(r.total.done == r.runs_per_level.back());
    CHECK(r.total.skipped == 0);
    CHECK(r.total.planned == r.runs_per_level.back());
    CHECK(r.last.done == 0);
    CHECK(r.total.wall_seconds > r.last.wall_seconds);
    o.output = snake_test::tmp("adaptive_full.h5");
    snake::run_sweep(full, o);
    std::vector<std::string> ids;
    {
        const auto fa = snake::out::H5File::open(snake_test::tmp("adaptive.h5"), false);
        const auto ff = snake::out::H5File::open(snake_test::tmp("adaptive_full.h5"), false);
        const auto root = fa.root_attrs();
        CHECK(std::get<std::int64_t>(root.at("complete")) == 1);
        CHECK(std::get<std::int64_t>(root.at("adaptive_levels")) == 1);
        // the grid's values as the config expands them (0.1 + 3 x 0.3 is 0.9999999999999999),
        // stored as arrays in /grid (sweeps/file/sweep_schema.hpp)
        const snake::SweepGrid stored = snake::read_sweep_grid(fa);
        REQUIRE(stored.values("k"));
        REQUIRE(stored.values("a"));
        CHECK(*stored.values("k") == ad.axes[1].values.front());
        CHECK(*stored.values("a") == std::vector<double>{0.6, 1.0, 1.4});
        ids = fa.run_ids();
        CHECK(static_cast<std::int64_t>(ids.size()) == std::get<std::int64_t>(root.at("adaptive_runs")));
        CHECK(ids.size() == r.runs_per_level.back());
        CHECK(ids.size() >= 6);  // the first level: a in {0.6, 1.4} x k in {0.1, 0.7, 1.3}
        for (const std::string& id : ids) {
            INFO("run " << id);
            CHECK(fa.read_array("runs/" + id + "/omega") == ff.read_array("runs/" + id + "/omega"));
        }
        // the cells kept tile the 3 x 5 grid, every corner a run: what the diagram fills from
        CHECK(stored.cell_axes == std::vector<std::string>{"a", "k"});
        const std::set<std::string> run_set(ids.begin(), ids.end());
        std::vector<int> covered(15, 0);
        REQUIRE(!stored.cells.empty());
        for (const auto& [i0, i1, j0, j1] : stored.cells) {
            REQUIRE((i1 < 3 && j1 < 5 && i0 <= i1 && j0 <= j1));
            for (std::int64_t i : {i0, i1})
                for (std::int64_t j : {j0, j1}) CHECK(run_set.count(snake::run_group_name(i * 5 + j)));
            for (std::int64_t i = i0; i <= i1; ++i)
                for (std::int64_t j = j0; j <= j1; ++j) covered[static_cast<std::size_t>(i * 5 + j)] = 1;
        }
        CHECK(std::count(covered.begin(), covered.end(), 1) == 15);
    }
    // done again with --resume: nothing to run
    o.output = snake_test::tmp("adaptive.h5");
    o.force = false;
    o.resume = true;
    const auto again = snake::run_adaptive(ad, o);
    CHECK(again.last.done == 0);
    CHECK(again.total.done == 0);
    CHECK(again.total.skipped == ids.size());
    CHECK(snake::out::H5File::open(o.output, false).run_ids() == ids);
}

TEST_CASE("an [adaptive] config needs two axes", "[sweeps][adaptive]") {
    CHECK_THROWS_WITH(snake::parse_config("[vary]\nk = [1, 2]\n[adaptive]\nlevels = 2\n", "one.toml"),
                      Catch::Contains("one.toml:3") && Catch::Contains("two axes"));
    CHECK_THROWS_WITH(snake::parse_config("[vary]\nk = [1, 2]\na = [1, 2]\n[adaptive]\nlevels = 0\n", "z.toml"),
                      Catch::Contains("from 1 to 10"));
    CHECK_THROWS_WITH(snake::parse_config("[vary]\nk = [1, 2]\na = [1, 2]\n[adaptive]\nlevel = 2\n", "z.toml"),
                      Catch::Contains("expected levels"));
}
