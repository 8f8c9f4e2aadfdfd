add_library(snake_sweeps
  run_to_h5.cpp
  spec_options.cpp
  cmd_simulate.cpp
  cmd_run.cpp
  cmd_export.cpp
  cmd_merge.cpp
  cmd_keys.cpp
  cmd_wheel.cpp
  cmd_series.cpp
  cmd_classify.cpp
  config.cpp
  driver.cpp
  finished_run.cpp
  sweep_writer.cpp
  progress.cpp
  mpi_common.cpp
)
target_include_directories(snake_sweeps PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snake_sweeps PUBLIC snake_engine snake_wheel snake_classify snake_output CLI11::CLI11 OpenMP::OpenMP_CXX PkgConfig::TOMLPP Threads::Threads)
target_compile_definitions(snake_sweeps PUBLIC SNAKESWEEP_VERSION="${PROJECT_VERSION}")

if(MPI_CXX_FOUND)
  target_sources(snake_sweeps PRIVATE mpi_driver.cpp)
  target_link_libraries(snake_sweeps PUBLIC MPI::MPI_CXX)
  target_compile_definitions(snake_sweeps PUBLIC SNAKESWEEP_WITH_MPI=1)
else()
  target_sources(snake_sweeps PRIVATE mpi_stub.cpp)
endif()

add_executable(snakesweep cli_main.cpp)
target_link_libraries(snakesweep PRIVATE snake_sweeps)
