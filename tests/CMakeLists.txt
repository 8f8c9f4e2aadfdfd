# Catch2 v2 tests, mirroring the sources. Every TEST_CASE is one CTest entry; cases tagged
# [slow] get the CTest label "slow" and are left out of the default run (scripts/test.sh
# runs ctest -LE slow). Each test links the narrowest library it needs.
add_library(snake_catch_main OBJECT catch_main.cpp)
target_link_libraries(snake_catch_main PUBLIC Catch2::Catch2 PRIVATE snake_warnings)

# snake_test(NAME LIBRARY SOURCES... [BINARY] [UNIT] [COST SECONDS]): BINARY when it runs the
# snakesweep executable; UNIT for the fast tier (CTest label "unit", beside "default"): no
# subprocess, no browser, no physics beyond a few steps; `ctest -L unit` runs the tier (under
# 60 s on 2 cores: docs/validation/benchmarks.md). COST: about the seconds of the program's
# longest case (ctest -j2), so that `ctest -j` starts the long ones first: CTest learns no cost
# of a Catch2 case by itself (its cost file cuts names at the first space), and on a fresh
# checkout every test costs 0 and runs in the order written here, the long ones last.
function(snake_test name library)
  cmake_parse_arguments(PARSE_ARGV 2 opt "BINARY;UNIT" "COST" "")
  set(sources ${opt_UNPARSED_ARGUMENTS})
  add_executable(${name} ${sources} $<TARGET_OBJECTS:snake_catch_main>)
  # the libraries' private dependencies too: tests reach behind the public headers (engine/detail/, ...)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${library} snake_warnings PkgConfig::BULLET Eigen3::Eigen HDF5::HDF5
                                        PkgConfig::FFTW3 PkgConfig::TOMLPP)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SNAKESWEEP_BIN="$<TARGET_FILE:snakesweep>"
                                             SNAKESWEEP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                             SNAKESWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SNAKESWEEP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(opt_BINARY)
    add_dependencies(${name} snakesweep)
  endif()
  # "-w NoTests": a CTest entry whose filter runs no test case fails instead of passing.
  # Test names must not contain ',' (the discovery script splits names on it).
  # Under the sanitizers, the memory-bound test of the sweep driver needs ASan's quarantine
  # off (freed memory is otherwise held back and counted as growth).
  set(env "")
  if(SNAKESWEEP_SANITIZE AND name STREQUAL "test_sweeps_run_driver")
    set(env ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0:quarantine_size_mb=0")
  endif()
  catch_discover_tests(${name} TEST_SPEC "~[slow]" TEST_PREFIX "${name}:" EXTRA_ARGS -w NoTests
                       TEST_LIST ${name}_DEFAULT_TESTS PROPERTIES LABELS default ${env})
  if(opt_UNIT)
    # a second label: Catch2's discovery passes no list-valued property, so a script run after
    # the discovered tests' own (CTest's TEST_INCLUDE_FILES, in order) labels them
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${name}_unit_label.cmake)
    file(WRITE ${script} "foreach(t IN LISTS ${name}_DEFAULT_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"default;unit\")\nendforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
  if(opt_COST)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${name}_cost.cmake)
    file(WRITE ${script} "foreach(t IN LISTS ${name}_DEFAULT_TESTS)\n  set_tests_properties(\"\${t}\" PROPERTIES COST ${opt_COST})\nendforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
  catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "${name}:" EXTRA_ARGS -w NoTests
                       PROPERTIES LABELS slow ${env})
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# The fault injector (LD_PRELOAD) of the crash-consistency tests: support/fault_shim.c.
add_library(fault_shim SHARED support/fault_shim.c)
target_link_libraries(fault_shim PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(fault_shim PRIVATE -Wall -Wextra)  # not snake_warnings: its -Wpedantic would come after -Wno-pedantic
target_compile_options(fault_shim PRIVATE -Wno-pedantic)  # dlsym's object-to-function pointer casts
# The command line in forked children, for tests of thousands of commands: support/cli_forkserver.cpp.
add_executable(cli_forkserver support/cli_forkserver.cpp)
target_link_libraries(cli_forkserver PRIVATE snake_cli snake_warnings)
target_include_directories(cli_forkserver PRIVATE ${PROJECT_SOURCE_DIR})

snake_test(test_engine_controller snake_wheel engine/test_controller.cpp UNIT)
snake_test(test_engine_robot_spec snake_engine engine/test_robot_spec.cpp UNIT)
snake_test(test_engine_simulation_passive snake_engine engine/test_simulation_passive.cpp)
snake_test(test_engine_simulation_locomotion snake_engine engine/test_simulation_locomotion.cpp)
snake_test(test_base_suggest snake_base base/test_suggest.cpp UNIT)
snake_test(test_engine_determinism snake_engine engine/test_determinism.cpp)
snake_test(test_engine_simulation_state snake_engine engine/test_simulation_state.cpp)
snake_test(test_engine_arena snake_engine engine/test_arena.cpp)
snake_test(test_engine_fidelity snake_engine engine/test_fidelity.cpp)
snake_test(test_engine_detail_recorder snake_engine engine/detail/test_recorder.cpp UNIT)
snake_test(test_engine_detail_contact_model snake_engine engine/detail/test_contact_model.cpp UNIT)
snake_test(test_engine_detail_train_builder snake_engine engine/detail/test_train_builder.cpp UNIT)
snake_test(test_engine_detail_bullet_world snake_engine engine/detail/test_bullet_world.cpp UNIT)
snake_test(test_engine_stage_profile snake_engine engine/test_stage_profile.cpp UNIT)
snake_test(test_engine_wheel_model snake_wheel engine/wheel/test_model.cpp UNIT)
snake_test(test_engine_wheel_fixpoints snake_wheel engine/wheel/test_fixpoints.cpp UNIT)
snake_test(test_engine_wheel_bifurcations snake_wheel engine/wheel/test_bifurcations.cpp UNIT)
snake_test(test_engine_wheel_curves snake_wheel engine/wheel/test_curves.cpp)
snake_test(test_classify_labels_classify snake_classify classify/labels/test_classify.cpp COST 9)
snake_test(test_classify_labels_false_positives snake_classify classify/labels/test_false_positives.cpp COST 15)
snake_test(test_classify_signal_stationarity snake_classify classify/signal/test_stationarity.cpp UNIT)
snake_test(test_classify_testing_published_flows snake_classify classify/testing/test_published_flows.cpp)
snake_test(test_sweeps_studies_robot_labels snake_sweeps sweeps/studies/test_robot_labels.cpp UNIT)
snake_test(test_classify_signal_spectrum snake_classify classify/signal/test_spectrum.cpp UNIT)
snake_test(test_classify_model_tests_benettin "snake_classify;snake_wheel" classify/model_tests/test_benettin.cpp UNIT)
snake_test(test_classify_embedding_noise snake_classify classify/embedding/test_noise.cpp)
snake_test(test_classify_labels_multivariate snake_classify classify/labels/test_multivariate.cpp COST 12)
snake_test(test_classify_exponents_global_model snake_classify classify/exponents/test_global_model.cpp UNIT)
snake_test(test_classify_model_tests_cross_distance snake_classify classify/model_tests/test_cross_distance.cpp UNIT)
snake_test(test_classify_embedding_surrogates snake_classify classify/embedding/test_surrogates.cpp UNIT)
snake_test(test_classify_signal_ranks snake_classify classify/signal/test_ranks.cpp UNIT)
snake_test(test_classify_exponents_lyapunov snake_classify classify/exponents/test_lyapunov.cpp UNIT)
snake_test(test_classify_exponents_jacobians snake_classify classify/exponents/test_jacobians.cpp)
snake_test(test_classify_signal_fft snake_classify classify/signal/test_fft.cpp UNIT)
snake_test(test_classify_labels_label snake_classify classify/labels/test_label.cpp UNIT)
snake_test(test_classify_labels_label_stages snake_classify classify/labels/test_label_stages.cpp UNIT)
snake_test(test_output_h5_file snake_output output/test_h5_file.cpp UNIT)
snake_test(test_output_h5_probe snake_output output/test_h5_probe.cpp)
snake_test(test_output_output_file snake_output output/test_output_file.cpp UNIT)
snake_test(test_output_atomic_file snake_output output/test_atomic_file.cpp)
snake_test(test_output_chunk_pack snake_output output/test_chunk_pack.cpp UNIT)
add_executable(atomic_file_victim output/atomic_file_victim.cpp)
target_link_libraries(atomic_file_victim PRIVATE snake_output snake_warnings)
target_include_directories(atomic_file_victim PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_output_atomic_file atomic_file_victim fault_shim)
target_compile_definitions(test_output_atomic_file PRIVATE VICTIM_BIN="$<TARGET_FILE:atomic_file_victim>"
                                                           FAULT_SHIM="$<TARGET_FILE:fault_shim>")
snake_test(test_sweeps_config_config snake_sweeps sweeps/config/test_config.cpp UNIT)
snake_test(test_sweeps_config_kc_expect snake_sweeps sweeps/config/test_kc_expect.cpp UNIT)
snake_test(test_sweeps_config_toml_limits snake_sweeps sweeps/config/test_toml_limits.cpp UNIT)
snake_test(test_sweeps_config_every_key snake_sweeps sweeps/config/test_every_key.cpp)
snake_test(test_sweeps_run_finished_run snake_sweeps sweeps/run/test_finished_run.cpp UNIT)
snake_test(test_sweeps_run_early_stop snake_sweeps sweeps/run/test_early_stop.cpp)
snake_test(test_sweeps_file_ensembles snake_sweeps sweeps/file/test_ensembles.cpp UNIT)
snake_test(test_sweeps_file_sweep_schema snake_sweeps sweeps/file/test_sweep_schema.cpp UNIT)
snake_test(test_sweeps_file_label_sweep snake_sweeps sweeps/file/test_label_sweep.cpp)
snake_test(test_sweeps_run_driver snake_sweeps sweeps/run/test_driver.cpp BINARY COST 9)
snake_test(test_sweeps_studies_critical_k "snake_sweeps;snake_wheel" sweeps/studies/test_critical_k.cpp)
snake_test(test_sweeps_studies_continuation snake_sweeps sweeps/studies/test_continuation.cpp)
snake_test(test_sweeps_studies_robot_twin snake_sweeps sweeps/studies/test_robot_twin.cpp)
snake_test(test_sweeps_studies_model_chaos snake_sweeps sweeps/studies/test_model_chaos.cpp)
snake_test(test_sweeps_run_adaptive snake_sweeps sweeps/run/test_adaptive.cpp)
snake_test(test_sweeps_config_examples snake_sweeps sweeps/config/test_examples.cpp)
snake_test(test_sweeps_run_mpi_and_merge snake_sweeps sweeps/run/test_mpi_and_merge.cpp BINARY COST 9)
snake_test(test_sweeps_cli_cmd_simulate snake_output sweeps/cli/test_cmd_simulate.cpp BINARY)
snake_test(test_sweeps_cli_cmd_run snake_output sweeps/cli/test_cmd_run.cpp BINARY)
snake_test(test_sweeps_cli_cmd_keys snake_engine sweeps/cli/test_cmd_keys.cpp BINARY)
snake_test(test_sweeps_cli_parse_errors snake_engine sweeps/cli/test_parse_errors.cpp BINARY)
snake_test(test_sweeps_cli_cmd_series snake_classify sweeps/cli/test_cmd_series.cpp BINARY COST 8)
snake_test(test_sweeps_cli_cmd_kc snake_output sweeps/cli/test_cmd_kc.cpp BINARY COST 5)
snake_test(test_sweeps_cli_cmd_continuation snake_output sweeps/cli/test_cmd_continuation.cpp BINARY)
snake_test(test_sweeps_cli_cmd_report snake_output sweeps/cli/test_cmd_report.cpp BINARY COST 12)
snake_test(test_sweeps_cli_cmd_info snake_output sweeps/cli/test_cmd_info.cpp BINARY)
snake_test(test_sweeps_cli_cmd_classify snake_output sweeps/cli/test_cmd_classify.cpp BINARY)
snake_test(test_sweeps_cli_outputs snake_output sweeps/cli/test_outputs.cpp BINARY)
snake_test(test_sweeps_cli_hostile_input snake_output sweeps/cli/test_hostile_input.cpp BINARY)
snake_test(test_scripts_plot_scripts snake_output scripts/test_plot_scripts.cpp BINARY COST 38)
snake_test(test_scripts_slurm_array snake_output scripts/test_slurm_array.cpp BINARY)
snake_test(test_sweeps_cli_crash_consistency snake_output sweeps/cli/test_crash_consistency.cpp BINARY COST 42)
add_dependencies(test_sweeps_cli_crash_consistency fault_shim)
add_dependencies(test_sweeps_cli_crash_consistency cli_forkserver)
target_compile_definitions(test_sweeps_cli_crash_consistency PRIVATE FAULT_SHIM="$<TARGET_FILE:fault_shim>"
                                                                     CLI_FORKSERVER="$<TARGET_FILE:cli_forkserver>")

# The architecture's rules (docs/architecture.md), checked on the sources.
add_test(NAME layout_check COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layout_check.cmake)
set_tests_properties(layout_check PROPERTIES LABELS "default;unit")

# The HDF5 reading layer against damaged and crafted files: every reader command on ~200
# mutations of a valid sweep file (tests/output/hostile_h5.py; about a minute on 2 cores): every
# 8th variant through the executable, the others through the fork server.
add_test(NAME test_output_hostile_h5
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/output/hostile_h5.py $<TARGET_FILE:snakesweep>
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/hostile_h5 --server $<TARGET_FILE:cli_forkserver>)
set_tests_properties(test_output_hostile_h5 PROPERTIES LABELS default TIMEOUT 900 COST 85)

# The command line stays thin: no file in sweeps/cli over 250 lines, no function over 60
# (tests/sweeps/cli/thin_cli.py; docs/architecture.md).
add_test(NAME test_scripts_plot_common COMMAND /usr/bin/python3 -m unittest -v test_plot_common
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set_tests_properties(test_scripts_plot_common PROPERTIES LABELS default)
# No reader outside the sweep file's schema parses a separator-joined attribute (the scripts,
# the package, the report's page, the docs); the label table's colours stay apart for
# colour-blind readers and in greyscale.
add_test(NAME test_sweeps_no_attribute_parsing
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/file/no_attribute_parsing.py ${PROJECT_SOURCE_DIR})
set_tests_properties(test_sweeps_no_attribute_parsing PROPERTIES LABELS default)
add_test(NAME test_classify_label_colours
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/classify/label_colours.py $<TARGET_FILE:snakesweep>)
set_tests_properties(test_classify_label_colours PROPERTIES LABELS default)
add_test(NAME test_sweeps_thin_cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/cli/thin_cli.py ${PROJECT_SOURCE_DIR})
set_tests_properties(test_sweeps_thin_cli PROPERTIES LABELS default)

# Every command line in the code blocks of README.md and docs/*.md runs (durations cut), and
# the checker fails on a page whose example does not (tests/docs/docs_commands.py).
add_test(NAME test_docs_commands
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_commands.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(test_docs_commands PROPERTIES LABELS default TIMEOUT 900 COST 68)
add_test(NAME test_docs_commands_fail_on_a_broken_page
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_commands.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/docs/broken_page.md)
set_tests_properties(test_docs_commands_fail_on_a_broken_page PROPERTIES LABELS default
                     PASS_REGULAR_EXPRESSION "1 commands run, 1 failed")

# The Python module (python/, docs/python.md "Run from Python"), where the set-up built it:
# unittest files mirroring python/, with the module on PYTHONPATH; and the walk-through of
# docs/python.md as python/examples/quickstart.py.
if(TARGET _snakesweep)
  foreach(part simulate simulation series sweep read)
    add_test(NAME test_python_${part}
             COMMAND /usr/bin/python3 -m unittest -v test_${part}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(test_python_${part} PROPERTIES LABELS default TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SNAKESWEEP_BIN=$<TARGET_FILE:snakesweep>;SNAKESWEEP_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;SNAKESWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  add_test(NAME test_python_quickstart
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/python/examples/quickstart.py --out ${CMAKE_CURRENT_BINARY_DIR}/tmp/quickstart)
  set_tests_properties(test_python_quickstart PROPERTIES LABELS default TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # pip install . and pip wheel . offline in throw-away environments (tests/package/pip_test.sh)
  add_test(NAME test_package_pip
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/pip_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/pip)
  set_tests_properties(test_package_pip PROPERTIES LABELS default TIMEOUT 900 COST 24)
endif()

# cmake --install and a user's project against the installed package (tests/package/).
add_test(NAME test_package_install
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tmp/package -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.cmake)
set_tests_properties(test_package_install PROPERTIES LABELS default TIMEOUT 600)
