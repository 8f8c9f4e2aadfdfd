// A sweep file as a whole (its schema: sweep_schema.hpp; the layout: docs/output.md):
//   root attributes   program, version, config text/path/name/hash, run_count, swept,
//                     shard ("I/N"), complete (0/1), merged_from
//   /runs/<id>/       one group per finished run, id = 6-digit run id ("000042")
//   /summary          one row per finished run (run_to_h5.hpp's columns), then the label
//                     columns that `classify` adds (label_columns())
// plus the rules that keep it consistent: how a resumed file is checked, how shards are merged.
//
// Errors: SweepError (below; its status 2 for bad input, 1 for a failure while running) for a
// file that cannot be resumed or merged, out::H5Error for a damaged or foreign file,
// out::H5WriteError for a failed write.
#pragma once

#include "output/h5_file.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/file/ensembles.hpp"
#include "sweeps/file/sweep_schema.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake {

/// A sweep that cannot go on. status(): the exit status it calls for, 2 for bad input (a
/// file that exists, another config, no file to resume), 1 for a failure while running (a
/// write error such as a full disk).
class SweepError : public std::runtime_error {
public:
    explicit SweepError(const std::string& what, int status = 2) : std::runtime_error(what), status_(status) {}
    int status() const { return status_; }

private:
    int status_;
};

/// "I/N".
std::string shard_text(int shard_index, int shard_count);

/// Ids of the runs of one shard: shard_index, shard_index + shard_count, ... below run_count.
std::vector<std::size_t> shard_runs(std::size_t run_count, int shard_index, int shard_count);

/// s: where a run's statistics (and its label) begin: its stats.stat_from (later than the
/// transient for a run stopped early, sweeps/run/early_stop.hpp), or, in a file from before it
/// was recorded, the transient.
double statistics_start(const out::Attrs& run);

/// Why run `id`'s group cannot be trusted ("" if it can): H5File::verify_run (its data hash)
/// with every dataset's shape checked against the run's record (run_array_expect) first.
/// `attrs`, if given, receives the group's attributes (all of them, each checked), for the
/// caller's own checks.
std::string verify_run_record(const out::H5File& f, std::int64_t id, out::Attrs* attrs = nullptr);

/// The runs a sweep file may list, from its root attributes: run_count (0: not known, a
/// `simulate` file) and its shard ("I/N").
struct SummaryBounds {
    std::int64_t run_count = 0;
    int shard_index = 0, shard_count = 1;
    std::size_t shard_runs() const;  ///< the most rows /summary may have (npos: not known)
};
SummaryBounds summary_bounds(const out::Attrs& root);

/// /summary, with its row count checked against the file's runs before a row is read (a
/// /summary of 300,000 compressed rows in a sweep of 4 is refused, not read) and, with
/// check_ids, every run id unique, in 0 .. run_count - 1 and of the file's shard. What every
/// reader of a sweep file uses (info, classify, report, export, merge); --resume reads with
/// check_ids = false and repairs (a row listed twice or outside its shard is dropped).
/// Throws out::H5Error naming the file and the row.
std::vector<out::Row> read_sweep_summary(const out::H5File& f, bool check_ids = true);

/// Why the run ids of `rows` are not those of a sweep file of `bounds` ("" if they are):
/// the first id listed twice, outside the grid or outside the shard.
std::string summary_id_problem(const std::vector<out::Row>& rows, const SummaryBounds& bounds);

/// Opens a sweep file for reading (or writing) with sweep_schema(): what every command that
/// reads one uses. Throws out::H5Error for a damaged or foreign file.
out::H5File open_sweep_file(const std::string& path, bool writable);

/// Root attributes of a new sweep file (complete = 0).
out::Attrs sweep_root_attributes(const SweepConfig& c, int shard_index, int shard_count);
/// The grid of a config (every swept parameter and its values; no cells), for /grid.
SweepGrid sweep_grid_of(const SweepConfig& c);

/// True if `path` is an empty file (after rolling back an interrupted commit): a sweep
/// killed before its first commit, which --resume simply starts again.
bool empty_sweep_file(const std::string& path);

/// Opens `path` to complete it: it must exist and have been made by this config and shard.
/// Throws SweepError saying what does not match.
out::H5File open_to_resume(const std::string& path, const SweepConfig& c, int shard_index, int shard_count);

/// What `snakesweep info` shows: a sweep file's identity and progress, from its root
/// attributes and /summary (readable while the sweep runs: the last commit).
struct SweepInfo {
    std::string program, program_version, created, config_name, config_path, config_hash, shard, swept, merged_from;
    std::string preset;  ///< the preset the config ran with ("" in files written before it was stored)
    std::int64_t format_version = 0;
    std::int64_t run_count = 0;  ///< runs of the config (all shards); 0 if unknown (simulate)
    std::size_t finished = 0;    ///< rows of /summary
    bool complete = false;
    std::int64_t adaptive_levels = 0;  ///< > 0: an adaptive sweep (docs/adaptive.md), of run_count
    bool labelled = false;                              ///< /summary has the label columns
    std::vector<std::pair<std::string, std::size_t>> statuses, labels;  ///< counts: statuses by name, labels in physical order
    std::string config;                ///< the config text (root attribute "config")
    std::int64_t shard_runs = 0;       ///< runs of this file's shard (run_count without shards); 0 if unknown
    std::uintmax_t file_bytes = 0;     ///< size of the file on disk
    /// The range of every swept parameter over the finished runs, in the config's order
    /// (without a sweep config: every parameter column that varies).
    struct Range {
        std::string name, units;
        double min = 0, max = 0;
        std::size_t values = 0;        ///< distinct values
    };
    std::vector<Range> ranges;
    Ensembles ensembles;               ///< per cell of the other swept parameters, when seed is swept
    /// Where the runs ended (columns stopped_at, stop_reason; absent in files from before them).
    struct Stops {
        bool recorded = false;
        std::vector<std::pair<std::string, std::size_t>> reasons;  ///< counts by stop_reason
        std::size_t settled = 0;         ///< runs stopped early ("settled: ...")
        double simulated = 0;            ///< s, the runs' simulated time (sum of stopped_at)
        double full = 0;                 ///< s, the same runs' durations
    } stops;
};
SweepInfo read_sweep_info(const std::string& path);
/// The swept parameters a file names (its root attribute "swept", comma-separated), in the
/// config's order; none for a file of `simulate`.
std::vector<std::string> swept_parameters(const out::Attrs& root);
/// The same of a file already open (what `report` reads once for the page and its summary).
SweepInfo read_sweep_info(const out::H5File& f);

struct MergeResult {
    std::size_t runs = 0;                ///< runs in the merged file
    std::int64_t total = 0;              ///< runs of the config
    std::vector<std::int64_t> missing;   ///< the first (at most 20) run ids in no input
    std::int64_t missing_count = 0;      ///< how many run ids of 0..total-1 are in no input
};

/// Joins shard files of one sweep into `output` (written to a temporary file and renamed).
/// Throws SweepError for inputs of different configs, a run in two inputs or an existing
/// output without `force`; out::H5Error for unreadable files.
MergeResult merge_sweep_files(const std::vector<std::string>& inputs, const std::string& output, bool force);

}  // namespace snake
