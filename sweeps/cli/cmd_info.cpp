// snakesweep info OUT.h5 [--json]: what a sweep file holds (its config, shard, how many runs
// are finished of how many, complete or not, the count of each status and label). Safe
// while the sweep runs: it reads the last commit and never blocks the writer.
#include "sweeps/cli/commands.hpp"
#include "sweeps/file/info_report.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace snake {

CommandRunner add_info_command(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    auto config = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("info", "what a sweep file holds: config, progress, statuses and labels");
    cmd->footer("Example: snakesweep info pd.h5\n"
                "         snakesweep info pd.h5 --json --config   (with the config text)");
    cmd->add_option("file", *path, "snakesweep HDF5 file")->required()->type_name("OUT.h5");
    cmd->add_flag("--json", *json, "one JSON object");
    cmd->add_flag("--config", *config, "also print the config text the file was made from");
    return [path, json, config]() -> int {
        const SweepInfo i = read_sweep_info(*path);
        std::printf("%s", (*json ? to_json(i, *path, *config) : to_text(i, *path, *config)).c_str());
        return 0;
    };
}

}  // namespace snake
