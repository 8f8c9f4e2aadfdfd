// snakesweep export OUT.h5 [--csv | --json] [--ensembles] [-o FILE]: the summary table (or its
// ensembles, one row per cell) as CSV or JSON.
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/cli/commands.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace snake {

namespace {
struct ExportArgs {
    std::string input, output;
    bool csv = false, json = false, ensembles = false, force = false;
};

}  // namespace

CommandRunner add_export_command(CLI::App& app) {
    auto args = std::make_shared<ExportArgs>();
    CLI::App* cmd = app.add_subcommand("export", "write the /summary table of a sweep file as CSV or JSON");
    cmd->footer("Example: snakesweep export pd.h5 --csv -o summary.csv\n"
                "         snakesweep export pd.h5 --json | python3 -m json.tool\n"
                "         snakesweep export ensemble.h5 --ensembles -o shares.csv");
    cmd->add_option("file", args->input, "snakesweep HDF5 file")->required()->type_name("OUT.h5");
    CLI::Option* csv = cmd->add_flag("--csv", args->csv, "CSV (the default)");
    cmd->add_flag("--json", args->json, "JSON: an array with one object per run")->excludes(csv);
    cmd->add_flag("--ensembles", args->ensembles,
                  "one row per cell of an ensemble (seed swept): counts, shares with Wilson 95 % intervals, means +- standard errors");
    cmd->add_option("-o,--output", args->output, "write to FILE instead of standard output ('-': standard output)")
        ->type_name("FILE");
    cmd->add_flag("--force", args->force, "overwrite an existing -o file");
    return [args]() -> int {
        std::unique_ptr<out::OutputFile> file;  // checked (not an input, a file to write) before reading
        if (!args->output.empty() && args->output != "-") {
            out::check_new_output(args->output, {args->input}, args->force);
            file = std::make_unique<out::OutputFile>(args->output, std::vector{args->input});
        }
        const out::H5File f = open_sweep_file(args->input, false);
        auto cols = f.summary_columns();
        auto rows = read_sweep_summary(f);
        if (args->ensembles) {
            const Ensembles e = find_ensembles(cols, rows, swept_parameters(f.root_attrs()));
            if (!e.any())
                bad_input(args->input + ": not an ensemble (seed is not a swept parameter; docs/config.md, seed)");
            cols = ensemble_columns(e);
            rows = ensemble_rows(e);
        }
        const std::string text = args->json ? out::summary_json(cols, rows) : out::summary_csv(cols, rows);
        if (file) file->stream() << text;
        else std::cout << text;
        if (file) file->commit();  // standard output: checked in main (out::finish_stdout)
        return 0;
    };
}

}  // namespace snake
