#include "sweeps/run/adaptive.hpp"

#include "base/format.hpp"
#include "output/h5_file.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/file/label_sweep.hpp"
#include "sweeps/file/writer_lock.hpp"

#include <map>
#include <set>
#include <string>

namespace snake {

std::vector<std::size_t> coarse_indices(std::size_t n, std::size_t stride) {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < n; i += stride) v.push_back(i);
    if (n > 0 && v.back() != n - 1) v.push_back(n - 1);
    return v;
}

std::vector<Cell> first_cells(std::size_t na, std::size_t nb, int levels) {
    const std::size_t stride = std::size_t{1} << levels;
    const auto ia = coarse_indices(na, stride), jb = coarse_indices(nb, stride);
    std::vector<Cell> cells;
    for (std::size_t p = 0; p < std::max<std::size_t>(ia.size() - 1, 1); ++p)
        for (std::size_t q = 0; q < std::max<std::size_t>(jb.size() - 1, 1); ++q)
            cells.push_back({ia[p], ia[std::min(p + 1, ia.size() - 1)], jb[q], jb[std::min(q + 1, jb.size() - 1)]});
    return cells;
}

AdaptiveResult run_adaptive(const SweepConfig& c, const SweepOptions& o) {
    if (c.axes.size() != 2)
        throw SweepError("[adaptive] refines a diagram over two axes ([vary] keys or [[zip]] groups); " + c.path +
                         " has " + std::to_string(c.axes.size()));
    if (o.shard_count > 1) throw SweepError("[adaptive] sweeps cannot be sharded (each level needs the last one's labels)");
    const std::size_t na = c.axes[0].size(), nb = c.axes[1].size();
    auto id = [nb](std::size_t i, std::size_t j) { return i * nb + j; };
    std::vector<Cell> cells = first_cells(na, nb, c.adaptive_levels);
    std::set<std::size_t> chosen;
    std::vector<Cell> kept;  // the cells not split: they tile the grid at the end
    auto add_corners = [&](const std::vector<Cell>& cs) {
        for (const Cell& k : cs)
            for (std::size_t i : {k.i0, k.i1})
                for (std::size_t j : {k.j0, k.j1}) chosen.insert(id(i, j));
    };
    add_corners(cells);

    AdaptiveResult r;
    r.full = na * nb;
    SweepOptions lo = o;
    lo.final_pass = false;
    std::size_t ran = 0;  // runs asked for so far
    auto add = [&r](const SweepResult& level) {
        r.total.done += level.done;
        r.total.failed += level.failed;
        r.total.wall_seconds += level.wall_seconds;
        r.total.writer_seconds += level.writer_seconds;
        r.total.writer_cpu_seconds += level.writer_cpu_seconds;
        r.total.writer_wait_seconds += level.writer_wait_seconds;
        r.total.commits += level.commits;
        r.total.repaired.insert(r.total.repaired.end(), level.repaired.begin(), level.repaired.end());
        r.total.interrupted = level.interrupted;
    };
    std::map<std::int64_t, std::string> label;  // every run's, labelled once over the levels
    while (true) {
        if (chosen.size() > ran) {
            lo.only.assign(chosen.begin(), chosen.end());
            r.last = run_sweep(c, lo);
            add(r.last);
            r.runs_per_level.push_back(chosen.size());
            ran = chosen.size();
            lo.resume = true;  // the next levels add to the file
            lo.force = false;
            if (r.last.interrupted) return r;
        }
        if (cells.empty()) break;
        for (auto& [run, lab] : labels_of_sweep_file(o.output, cls::RobotThresholds{}, false, o.threads, &label)) label[run] = lab;
        cells = refine(
            cells,
            [&](std::size_t i, std::size_t j) {
                const auto it = label.find(static_cast<std::int64_t>(id(i, j)));
                return it == label.end() ? std::string("?") : it->second;
            },
            &kept);
        add_corners(cells);
    }
    // The end: the file marked complete, with the grid it samples (for the diagram).
    lo.only.assign(chosen.begin(), chosen.end());
    lo.final_pass = true;
    lo.progress = false;
    const std::size_t done_by_levels = r.total.done;
    r.last = run_sweep(c, lo);
    add(r.last);
    r.total.planned = chosen.size();
    // the final pass finds every chosen run: those there at the start and those done above
    r.total.skipped = r.last.skipped >= done_by_levels ? r.last.skipped - done_by_levels : 0;
    {
        WriterLock lock(o.output);
        out::H5File f = open_sweep_file(o.output, true);
        f.set_attr("/", "adaptive_levels", static_cast<std::int64_t>(c.adaptive_levels));
        f.set_attr("/", "adaptive_runs", static_cast<std::int64_t>(chosen.size()));
        SweepGrid grid = sweep_grid_of(c);
        for (const Cell& k : kept)
            grid.cells.push_back({static_cast<std::int64_t>(k.i0), static_cast<std::int64_t>(k.i1), static_cast<std::int64_t>(k.j0),
                                  static_cast<std::int64_t>(k.j1)});
        grid.cell_axes = {c.axes[0].names.front(), c.axes[1].names.front()};
        write_sweep_grid(f, grid);
        f.flush();
    }
    return r;
}

}  // namespace snake
