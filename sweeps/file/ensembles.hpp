// Ensembles of a sweep file: a sweep with `seed` among its swept parameters runs each cell of
// the other swept parameters several times from starts a little apart (docs/config.md, seed),
// and what it measures per cell is the share of each mode, not one draw. Read by `info`
// (text and --json "ensembles"), `export --ensembles` (one row per cell) and `report`.
//
//   cell      the values of the swept parameters other than seed (none: one cell)
//   members   the runs of the cell (their run ids, in id order)
//   labels    per label the count, the share and its Wilson score 95 % interval; every label
//             present in the file, in physical order (stationary .. chaotic, diverged, error)
//   results   per numeric result the mean and its standard error over the members where it
//             is a number (a NaN -- not computed -- is left out; n says over how many)
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "output/run_data.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace snake {

/// The Wilson score interval of a share k / n at z standard deviations (1.96: 95 %); for
/// n = 0 the whole [0, 1]. Unlike the normal approximation it stays inside [0, 1] and is not
/// empty at k = 0 or k = n.
struct ShareInterval {
    double share = 0, low = 0, high = 1;
};
ShareInterval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054);

struct EnsembleCell {
    std::vector<double> cell;             ///< one value per Ensembles::axes
    std::vector<std::int64_t> members;    ///< run ids, ascending
    struct Share {
        std::size_t count = 0;
        ShareInterval interval;
    };
    std::vector<Share> labels;            ///< one per Ensembles::labels
    struct Mean {
        std::size_t n = 0;                ///< members where the result is a number
        double mean = 0, error = 0;       ///< NaN for n = 0; error (standard error) NaN for n < 2
    };
    std::vector<Mean> results;            ///< one per Ensembles::results
};

struct Ensembles {
    std::vector<std::string> axes;          ///< the swept parameters but seed, in the config's order
    std::vector<std::string> axis_units;    ///< their units ("" or "1": none)
    bool labelled = false;                  ///< the file has the label column (else: counts of status)
    std::vector<std::string> labels;        ///< labels present (or statuses, unlabelled), physical order
    std::vector<std::string> results;       ///< numeric result columns, summary order
    std::vector<std::string> result_units;
    std::vector<EnsembleCell> cells;        ///< in the order of their first run
    /// True if the file is an ensemble: seed is swept.
    bool any() const { return !cells.empty(); }
};

/// The ensembles of a summary table whose swept parameters are `swept`; none (no cells) when
/// seed is not one of them or the table has no run_id or seed column.
Ensembles find_ensembles(const std::vector<out::Column>& columns, const std::vector<out::Row>& rows,
                         const std::vector<std::string>& swept);

/// "k 1 N, a 1.5" of a cell (axis names with their values and units).
std::string cell_text(const Ensembles& e, const EnsembleCell& c);

/// One JSON array, an object per cell: {"cell": {"k": 1, ...}, "members": N, "runs": [ids],
/// "labels": {"meandering": n, ...}, "shares": {"meandering": {"share": s, "low": l, "high": h}},
/// "results": {"mean_omega": {"mean": m, "error": e, "n": n}, ...}} (null for NaN).
std::string ensembles_json(const Ensembles& e);

/// The ensembles as a table (what `export --ensembles` writes as CSV or JSON): the cell's
/// values, members, then per label count_<label>, share_<label>, share_<label>_low/_high,
/// then per result <result>_mean, <result>_error, <result>_n; with units and descriptions.
std::vector<out::Column> ensemble_columns(const Ensembles& e);
std::vector<out::Row> ensemble_rows(const Ensembles& e);

}  // namespace snake
