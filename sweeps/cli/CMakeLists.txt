# The `snakesweep` executable: one file per sub-command, the flags of the spec; the domain
# logic it calls lives in the libraries. The command line is an object library (cli_main.hpp)
# that the executable and the tests' fork server (tests/sweeps/cli/cli_forkserver.cpp) link.
add_library(snake_cli OBJECT
  cli_main.cpp
  spec_options.cpp
  cmd_simulate.cpp
  cmd_run.cpp
  cmd_export.cpp
  cmd_merge.cpp
  cmd_keys.cpp
  cmd_wheel.cpp
  cmd_series.cpp
  cmd_classify.cpp
  cmd_info.cpp
  cmd_kc.cpp
  cmd_continuation.cpp
  cmd_report.cpp
  cli_checks.cpp
  cli_errors.cpp
  parse_errors.cpp
  command_record.cpp
)
target_link_libraries(snake_cli PUBLIC snake_sweeps snake_wheel CLI11::CLI11 PkgConfig::TOMLPP PRIVATE snake_warnings)
add_executable(snakesweep main.cpp)
target_link_libraries(snakesweep PRIVATE snake_cli snake_warnings)
# Users (README, scripts) run it as build/sweeps/snakesweep.
set_target_properties(snakesweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sweeps)
