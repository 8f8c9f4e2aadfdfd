# snake_sweeps: configs, the grid, the drivers (OpenMP, MPI), the sweep file's schema,
# labelling of a sweep file. The command line is sweeps/cli/.
add_library(snake_sweeps
  # studies/: what one robot or one series is measured with (engine, classify, output only)
  studies/robot_labels.cpp
  studies/robot_twin.cpp
  studies/model_chaos.cpp
  studies/critical_k.cpp
  studies/continuation.cpp
  # config/: a sweep config from TOML, its grid and hash
  config/toml_limits.cpp
  config/config.cpp
  config/config_toml.cpp
  config/sweep_size.cpp
  config/kc_expect.cpp
  # file/: the sweep file (schema, runs, labels, the writer's lock) and series inputs
  file/run_to_h5.cpp
  file/sweep_schema.cpp
  file/sweep_file.cpp
  file/writer_lock.cpp
  file/label_sweep.cpp
  file/series_input.cpp
  file/info_report.cpp
  file/ensembles.cpp
  # run/: running a sweep (OpenMP, MPI, adaptive), its writer, progress and interrupts
  run/finished_run.cpp
  run/early_stop.cpp
  run/kc_check.cpp
  run/progress.cpp
  run/interrupt.cpp
  run/sweep_writer.cpp
  run/driver.cpp
  run/adaptive.cpp
  run/run_config.cpp
  run/mpi_common.cpp
  # report/: the HTML report of a sweep file
  report/report.cpp
  report/report_run.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
)
# The report page's own files, compiled in (sweeps/report/report.hpp).
set(SNAKE_REPORT_ASSETS index.html report.js report.css)
list(TRANSFORM SNAKE_REPORT_ASSETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/ OUTPUT_VARIABLE _report_asset_paths)
string(REPLACE ";" "," _report_asset_list "${SNAKE_REPORT_ASSETS}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
          -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/report/assets "-DFILES=${_report_asset_list}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/embed.cmake
  DEPENDS ${_report_asset_paths} ${CMAKE_CURRENT_SOURCE_DIR}/report/assets/embed.cmake
  COMMENT "Embedding the report page's files"
  VERBATIM)

add_library(snakesweep::sweeps ALIAS snake_sweeps)
# toml++ only behind the private sweeps/config/toml_reader.hpp
target_link_libraries(snake_sweeps PUBLIC snake_engine snake_classify snake_output OpenMP::OpenMP_CXX Threads::Threads
                                   PRIVATE PkgConfig::TOMLPP Eigen3::Eigen $<BUILD_INTERFACE:snake_warnings>)
target_compile_definitions(snake_sweeps PUBLIC SNAKESWEEP_VERSION="${PROJECT_VERSION}")

if(MPI_CXX_FOUND)
  target_sources(snake_sweeps PRIVATE run/mpi_driver.cpp)
  target_link_libraries(snake_sweeps PRIVATE MPI::MPI_CXX)  # behind sweeps/run/mpi_driver.cpp
  target_compile_definitions(snake_sweeps PUBLIC SNAKESWEEP_WITH_MPI=1)
else()
  target_sources(snake_sweeps PRIVATE run/mpi_stub.cpp)
endif()

add_subdirectory(cli)
