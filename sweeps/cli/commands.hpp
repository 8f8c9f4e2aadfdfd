// Sub-commands of the `snakesweep` command line. Each adds itself to the app and returns
// the function that runs it after parsing: its exit status, or it throws (cli_errors.hpp).
#pragma once

#include "sweeps/cli/cli_errors.hpp"

#include <CLI/CLI.hpp>

#include <functional>

namespace snake {

using CommandRunner = std::function<int()>;

CommandRunner add_simulate_command(CLI::App& app);
CommandRunner add_run_command(CLI::App& app);
CommandRunner add_export_command(CLI::App& app);
CommandRunner add_merge_command(CLI::App& app);
CommandRunner add_keys_command(CLI::App& app);
CommandRunner add_wheel_command(CLI::App& app);
CommandRunner add_series_command(CLI::App& app);
CommandRunner add_classify_command(CLI::App& app);
CommandRunner add_info_command(CLI::App& app);
CommandRunner add_kc_command(CLI::App& app);
CommandRunner add_continuation_command(CLI::App& app);
CommandRunner add_report_command(CLI::App& app);

}  // namespace snake
