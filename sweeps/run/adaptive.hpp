// An adaptive phase diagram: a sweep over two axes that refines itself where the labels of
// neighbouring runs differ (quadtree-style), so a sharp boundary costs a fraction of the full
// grid at the same resolution.
//
// The config's two axes define the finest grid; `[adaptive] levels = L` starts on every
// 2^L-th value of each axis (and the last), labels those runs (classify), and splits every
// cell whose four corners do not all carry the same label into four, adding the new corner
// runs, until cells are one grid step wide. A cell whose corners agree is taken to hold
// their label throughout (what the adaptive diagram cannot see: an island of another mode
// smaller than the cell that holds it, docs/adaptive.md). Run ids are the full grid's, so
// the file is a subset of the full sweep (comparable run by run), `--resume` completes
// it (the levels follow from the labels of finished runs). The cells kept are stored (root
// dataset /grid/adaptive_cells: i0, i1, j0, j1 per cell over /grid/<axis> of adaptive_cells_axes), and
// plot_phase_diagram.py gives a point not run the label of the kept cell that holds it, where
// that cell's corners still agree (a nearest run may lie across a boundary in a split cell).
//
// Errors: SweepError for a config that cannot be refined (not two axes, sharded) and what
// run_sweep throws (driver.hpp).
#pragma once

#include "sweeps/config/config.hpp"
#include "sweeps/run/driver.hpp"

#include <cstddef>
#include <vector>

namespace snake {

struct AdaptiveResult {
    SweepResult last;                        ///< of the last level's sweep (its `interrupted`: the
                                             ///< signal that stopped it, then resumable)
    /// Over every level: runs done and failed now, wall and writer seconds; `skipped` the chosen
    /// runs already in the file when the adaptive sweep began (resumed), `planned` all chosen.
    SweepResult total;
    std::vector<std::size_t> runs_per_level; ///< runs asked for at each level (cumulative)
    std::size_t full = 0;                    ///< runs of the full grid
};

/// The corner points of the first level: every stride-th index of an axis of n values, and
/// the last (n - 1).
std::vector<std::size_t> coarse_indices(std::size_t n, std::size_t stride);

/// One refinement: cells [i0, i1] x [j0, j1] (index ranges of the two axes).
struct Cell {
    std::size_t i0, i1, j0, j1;
};
/// Splits every cell whose corners' labels differ (label_of(i, j)); returns the new cells
/// (cells one step wide in both directions are not split). `kept`, if given, receives the
/// cells not split: those whose corners agree (the diagram gives their points not run their
/// corners' label) and those one step wide.
template <class LabelOf>
std::vector<Cell> refine(const std::vector<Cell>& cells, LabelOf label_of, std::vector<Cell>* kept = nullptr) {
    std::vector<Cell> out;
    for (const Cell& c : cells) {
        const auto l = label_of(c.i0, c.j0);
        if ((c.i1 - c.i0 <= 1 && c.j1 - c.j0 <= 1) ||
            (l == label_of(c.i1, c.j0) && l == label_of(c.i0, c.j1) && l == label_of(c.i1, c.j1))) {
            if (kept) kept->push_back(c);
            continue;
        }
        auto halves = [](std::size_t lo, std::size_t hi) {
            std::vector<std::pair<std::size_t, std::size_t>> h;
            if (hi - lo > 1) {
                h.push_back({lo, (lo + hi) / 2});
                h.push_back({(lo + hi) / 2, hi});
            } else {
                h.push_back({lo, hi});
            }
            return h;
        };
        for (auto [a, b] : halves(c.i0, c.i1))
            for (auto [d, e] : halves(c.j0, c.j1)) out.push_back({a, b, d, e});
    }
    return out;
}

/// The first level's cells over an na x nb grid (corners every 2^levels-th index and the last).
std::vector<Cell> first_cells(std::size_t na, std::size_t nb, int levels);

/// Every point an adaptive sweep runs when the labels are known in advance (label_of(i, j)):
/// the corners of the first level's cells, then of every refined cell; ids i * nb + j.
template <class LabelOf>
std::vector<std::size_t> adaptive_plan(std::size_t na, std::size_t nb, int levels, LabelOf label_of) {
    std::vector<bool> on(na * nb, false);
    std::vector<Cell> cells = first_cells(na, nb, levels);
    while (!cells.empty()) {
        for (const Cell& c : cells)
            for (std::size_t i : {c.i0, c.i1})
                for (std::size_t j : {c.j0, c.j1}) on[i * nb + j] = true;
        cells = refine(cells, label_of);
    }
    std::vector<std::size_t> ids;
    for (std::size_t id = 0; id < on.size(); ++id)
        if (on[id]) ids.push_back(id);
    return ids;
}

/// Runs the adaptive sweep of `config` (config.adaptive_levels > 0, exactly two axes). Throws
/// SweepError as run_sweep does, and for a config that is not two-dimensional.
AdaptiveResult run_adaptive(const SweepConfig& config, const SweepOptions& options);

}  // namespace snake
