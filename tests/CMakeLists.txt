# Catch2 v2 tests. Every TEST_CASE is one CTest entry; cases tagged [slow] get the CTest
# label "slow" and are left out of the default run (scripts/test.sh runs ctest -LE slow).
add_library(snake_catch_main OBJECT catch_main.cpp)
target_link_libraries(snake_catch_main PUBLIC Catch2::Catch2)

function(snake_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:snake_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 snake_sweeps)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SNAKESWEEP_BIN="$<TARGET_FILE:snakesweep>"
                                             SNAKESWEEP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                             SNAKESWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # "-w NoTests": a CTest entry whose filter runs no test case fails instead of passing.
  # Test names must not contain ',' (the discovery script splits names on it).
  catch_discover_tests(${name} TEST_SPEC "~[slow]" TEST_PREFIX "${name}:" EXTRA_ARGS -w NoTests)
  catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "${name}:" EXTRA_ARGS -w NoTests
                       PROPERTIES LABELS slow)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

snake_test(test_engine_controller engine/test_controller.cpp)
snake_test(test_engine_robot_spec engine/test_robot_spec.cpp)
snake_test(test_engine_simulation engine/test_simulation_passive.cpp)
snake_test(test_engine_locomotion engine/test_simulation_locomotion.cpp)
snake_test(test_engine_determinism engine/test_determinism.cpp)
snake_test(test_engine_arena engine/test_arena.cpp)
snake_test(test_engine_wheel_model engine/test_wheel_model.cpp)
snake_test(test_engine_wheel_fixpoints engine/test_wheel_fixpoints.cpp)
snake_test(test_engine_wheel_bifurcations engine/test_wheel_bifurcations.cpp)
snake_test(test_classify_series classify/test_classify.cpp)
snake_test(test_classify_robot_labels classify/test_robot_labels.cpp)
snake_test(test_classify_spectrum classify/test_spectrum.cpp)
snake_test(test_output_h5_file output/test_h5_file.cpp)
snake_test(test_sweeps_simulate sweeps/test_cmd_simulate.cpp)
snake_test(test_sweeps_config sweeps/test_config.cpp)
snake_test(test_sweeps_driver sweeps/test_driver.cpp)
snake_test(test_sweeps_cmd_run sweeps/test_cmd_run.cpp)
snake_test(test_sweeps_mpi_and_merge sweeps/test_mpi_and_merge.cpp)
snake_test(test_sweeps_cmd_keys sweeps/test_cmd_keys.cpp)
snake_test(test_sweeps_cmd_series sweeps/test_cmd_series.cpp)
add_dependencies(test_sweeps_cmd_series snakesweep)
add_dependencies(test_sweeps_cmd_keys snakesweep)
add_dependencies(test_sweeps_mpi_and_merge snakesweep)
add_dependencies(test_sweeps_cmd_run snakesweep)
add_dependencies(test_sweeps_driver snakesweep)
add_dependencies(test_sweeps_simulate snakesweep)
