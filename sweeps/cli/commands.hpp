// Sub-commands of the `snakesweep` command line. Each adds itself to the app and returns
// the function that runs it after parsing (exit status: 0 ok, 1 failure, 2 bad input).
#pragma once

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

/// Exit status for bad input (flags, configs, files).
constexpr int kExitBadInput = 2;

}  // namespace snake
