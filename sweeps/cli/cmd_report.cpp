// snakesweep report OUT.h5 -o DIR: a static HTML page of a sweep file (sweeps/report/report.hpp).
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/report/report.hpp"

#include <cstdio>
#include <memory>

namespace snake {

namespace {
struct ReportArgs {
    std::string input, output;
    ReportOptions options;
};
}  // namespace

CommandRunner add_report_command(CLI::App& app) {
    auto args = std::make_shared<ReportArgs>();
    CLI::App* cmd = app.add_subcommand("report", "a static HTML page of a sweep file: phase diagram, and every run a click away");
    cmd->add_option("file", args->input, "snakesweep HDF5 file")->required()->type_name("OUT.h5");
    cmd->add_option("-o,--output", args->output,
                    "directory to write (index.html, report.js, report.css, data/); an existing one is replaced "
                    "only if it is empty or an earlier report")
        ->required()
        ->type_name("DIR");
    cmd->add_option("--max-points", args->options.max_points, "samples per drawn series at most (evenly strided)")
        ->check(CLI::Range(std::size_t{10}, std::size_t{1000000}))
        ->capture_default_str();
    cmd->footer("Example: snakesweep report pd.h5 -o pd_report && xdg-open pd_report/index.html\n"
                "The page needs no server and no network: open index.html from disk.");
    return [args]() -> int {
        const ReportResult r = write_report(args->input, args->output, args->options);
        std::printf("snakesweep report: %s/index.html: %zu runs, %.1f MB\n", r.directory.c_str(), r.runs,
                    static_cast<double>(r.bytes) / 1e6);
        return 0;
    };
}

}  // namespace snake
