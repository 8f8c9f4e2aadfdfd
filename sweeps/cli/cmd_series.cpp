// snakesweep series FILE.csv [--column NAME] [--dt DT] [--json]; also FILE.h5:/path/to/dataset.
// "Is this chaotic?" for anyone's time series: the label and its evidence.
#include "classify/labels/evidence_report.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/file/series_input.hpp"

#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct SeriesArgs {
    cls::Thresholds th;
    std::string input, column, curve;
    std::vector<std::string> columns;  // several: a mixed embedding
    double dt = 0;
    double from = -1e300;  // time of the first sample to use
    bool json = false, force = false;
};

int run_series(const SeriesArgs& a) {
    if (!a.column.empty() && !a.columns.empty()) bad_input("give --column or --columns, not both");
    if (a.columns.size() == 1) bad_input("--columns needs at least two columns (one: --column)");
    if (!a.curve.empty()) {  // refused before anything is read or computed
        if (!a.columns.empty()) bad_input("--curve is for one column (--column)");
        out::check_new_output(a.curve, {series_input_file(a.input)}, a.force);
    }
    const SeriesInput in =
        read_series(a.input, a.columns.empty() ? std::vector<std::string>{a.column} : a.columns, a.dt, a.from);
    for (const std::string& w : in.warnings) note(w);
    try {
        if (!a.columns.empty()) {  // several columns of one system: the mixed embedding of multivariate.hpp
            const cls::MultivariateEvidence ev = cls::classify_multivariate(in.columns, in.dt, a.th);
            std::printf("%s", (a.json ? cls::to_json(ev, in.names) : cls::to_text(ev, in.names)).c_str());
            return 0;
        }
        const cls::Evidence ev = cls::classify_series(in.columns[0], in.dt, a.th);
        if (!a.curve.empty()) {
            out::OutputFile file(a.curve, {series_input_file(a.input)});
            file.stream() << cls::divergence_curves_csv(ev, in.names[0]);
            file.commit();
        }
        std::printf("%s", (a.json ? cls::to_json(ev, in.names[0]) : cls::to_text(ev, in.names[0])).c_str());
    } catch (const std::invalid_argument& e) {  // too short, constant, ...
        bad_input(a.input + ": " + e.what());
    }
    return 0;
}

}  // namespace

CommandRunner add_series_command(CLI::App& app) {
    auto args = std::make_shared<SeriesArgs>();
    CLI::App* cmd = app.add_subcommand("series", "classify one time series: fixedpoint, periodic, quasiperiodic, chaotic, noise or undetermined");
    cmd->footer("Example: snakesweep series data.csv --column x --dt 0.01 --json\n"
                "         snakesweep series pd.h5:/runs/000004/joint_yaw --column 3\n"
                "         snakesweep series pd.h5:/runs/000004/omega --columns 0,2,4,6,8   (several at once)");
    cmd->add_option("input", args->input, "CSV file (a header names the columns; a column t or time gives dt), or FILE.h5:/dataset")
        ->required()
        ->type_name("FILE.csv|FILE.h5:/path");
    cmd->add_option("--column", args->column, "column name (CSV) or index (HDF5 2-D dataset); default: the first data column");
    cmd->add_option("--columns", args->columns, "several columns of one system together, comma-separated (a mixed embedding)")
        ->delimiter(',')
        ->type_name("A,B,...");
    cmd->add_option("--dt", args->dt, "sampling interval (default: from the time column, else 1)")->check(CLI::PositiveNumber);
    cmd->add_flag("--json", args->json, "machine-readable output");
    cmd->add_option("--from", args->from, "leave out the samples before this time (a transient)");
    // each threshold within what it can mean (a share of 5 never finds lines; 0 finds them everywhere)
    cmd->add_option("--fixedpoint-tail", args->th.fixedpoint_tail, "last quarter's spread / total spread below this: fixedpoint, 0 to 1")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--line-share", args->th.line_share, "power share in spectral lines above this: (quasi)periodic, over 0, at most 1")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--surrogate-margin", args->th.surrogate_margin,
                    "deterministic if the prediction error is below this x the best surrogate's, over 0, at most 1")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--curve", args->curve, "write the divergence curves (Rosenstein, Kantz) and the fit region as CSV")
        ->type_name("FILE.csv");
    cmd->add_flag("--force", args->force, "overwrite an existing --curve file");
    return [args]() { return run_series(*args); };
}

}  // namespace snake
