# snake_sweeps: configs, the grid, the drivers (OpenMP, MPI), the sweep file's schema,
# labelling of a sweep file. The command line is sweeps/cli/.
add_library(snake_sweeps
  config.cpp
  config_toml.cpp
  series_input.cpp
  toml_limits.cpp
  run_to_h5.cpp
  sweep_file.cpp
  sweep_writer.cpp
  writer_lock.cpp
  label_sweep.cpp
  driver.cpp
  critical_k.cpp
  robot_twin.cpp
  adaptive.cpp
  model_tests.cpp
  continuation.cpp
  finished_run.cpp
  progress.cpp
  interrupt.cpp
  mpi_common.cpp
  report.cpp
  report_run.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
)
# The report page's own files, compiled in (sweeps/report.hpp).
set(SNAKE_REPORT_ASSETS index.html report.js report.css)
list(TRANSFORM SNAKE_REPORT_ASSETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/report_assets/ OUTPUT_VARIABLE _report_asset_paths)
string(REPLACE ";" "," _report_asset_list "${SNAKE_REPORT_ASSETS}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
          -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/report_assets "-DFILES=${_report_asset_list}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report_assets/embed.cmake
  DEPENDS ${_report_asset_paths} ${CMAKE_CURRENT_SOURCE_DIR}/report_assets/embed.cmake
  COMMENT "Embedding the report page's files"
  VERBATIM)

target_include_directories(snake_sweeps PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snake_sweeps PUBLIC snake_engine snake_classify snake_output OpenMP::OpenMP_CXX PkgConfig::TOMLPP Threads::Threads)
target_compile_definitions(snake_sweeps PUBLIC SNAKESWEEP_VERSION="${PROJECT_VERSION}")

if(MPI_CXX_FOUND)
  target_sources(snake_sweeps PRIVATE mpi_driver.cpp)
  target_link_libraries(snake_sweeps PUBLIC MPI::MPI_CXX)
  target_compile_definitions(snake_sweeps PUBLIC SNAKESWEEP_WITH_MPI=1)
else()
  target_sources(snake_sweeps PRIVATE mpi_stub.cpp)
endif()

add_subdirectory(cli)
