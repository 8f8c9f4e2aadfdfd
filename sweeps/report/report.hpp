// snakesweep report: a static, self-contained HTML page of a sweep file, to open in any
// browser from disk (no server, no network at view time, no third-party script).
//
//   DIR/index.html        the page: phase diagram (axes, slice and colour chosen on the page;
//                         an ensemble's cell drawn as bands of its labels' shares, a click
//                         lists its members),
//                         counts by status and label, the config, the list of runs
//   DIR/report.js, .css   the page's own code and style (sweeps/report/assets/)
//   DIR/data/summary.js   /summary with units, the root attributes, counts by status and label,
//                         an ensemble's cells (sweeps/file/ensembles.hpp: shares, intervals)
//   DIR/data/run_<id>.js  one run, loaded when its cell is clicked: every group attribute,
//                         omega(t) of the head's and the last car's left wheel, their Welch
//                         spectra after the transient, the ground trace (head and last car,
//                         the cars drawn at five times, walls, boxes where they started and
//                         ended) -- each series at most ReportOptions::max_points samples
//
// Written to DIR.partial and renamed when complete: a failed report leaves no half page
// under DIR. An existing DIR is replaced only if it is empty or an earlier report (it has
// the marker file .snakesweep-report); anything else is refused.
//
// Errors: OutputRefused for an output directory that may not be replaced, out::H5Error for an
// input that is not a sweep file, out::IoError for a failed write (the output as it was).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace snake {

struct ReportOptions {
    std::size_t max_points = 2000;  ///< samples per drawn series at most (evenly strided), >= 10
};

struct ReportResult {
    std::string directory;          ///< where the page is (out_dir without a trailing slash)
    std::size_t runs = 0;           ///< run pages written
    std::size_t bytes = 0;          ///< size of everything written
};

/// Writes the report of the snakesweep file `h5_path` into the directory `out_dir`. Throws
/// out::OutputRefused (an output that is an input, holds one, or is not empty nor an earlier
/// report), out::H5Error (not a snakesweep file, or a damaged one) or out::IoError (a write
/// failed: the output directory is then as it was). Through out::OutputDir.
ReportResult write_report(const std::string& h5_path, const std::string& out_dir, const ReportOptions& options = {});

namespace out {
class H5File;
}
namespace report_detail {
/// The JSON object of the run /runs/<id> of `f` (what data/run_<id>.js hands to the page).
std::string run_json(const out::H5File& f, const std::string& id, const ReportOptions& options);
/// The page's own files (sweeps/report/assets/, embedded at build time): name and content.
struct Asset {
    const char* name;
    const char* text;
};
extern const Asset kAssets[];
extern const std::size_t kAssetCount;
}  // namespace report_detail

}  // namespace snake
