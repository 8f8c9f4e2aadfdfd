add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE snake_engine)

add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE snake_sweeps)

add_executable(bench_wheel bench_wheel.cpp)
target_link_libraries(bench_wheel PRIVATE snake_wheel)

add_executable(bench_classify bench_classify.cpp)
target_link_libraries(bench_classify PRIVATE snake_classify snake_engine)
target_include_directories(bench_classify PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(bench_multibody bench_multibody.cpp)
target_link_libraries(bench_multibody PRIVATE snake_engine)

add_executable(bench_multibody_cars bench_multibody_cars.cpp)
target_link_libraries(bench_multibody_cars PRIVATE snake_engine)
target_include_directories(bench_multibody_cars PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(bench_state bench_state.cpp)
target_link_libraries(bench_state PRIVATE snake_engine)

# not a benchmark: the classifier's reference table of docs/classify.md
add_executable(classify_references classify_references.cpp)
target_link_libraries(classify_references PRIVATE snake_classify)
target_include_directories(classify_references PRIVATE ${PROJECT_SOURCE_DIR})

# The classifier's exponent against sampling and length (docs/validation/classify.md).
add_executable(classify_robustness classify_robustness.cpp)
target_link_libraries(classify_robustness PRIVATE snake_classify)
target_include_directories(classify_robustness PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(classify_flows classify_flows.cpp)
target_link_libraries(classify_flows PRIVATE snake_classify)
target_include_directories(classify_flows PRIVATE ${PROJECT_SOURCE_DIR})

# warnings, and the libraries' private dependencies (the benchmarks reach behind the public headers)
foreach(target bench_engine bench_sweep bench_wheel bench_classify bench_multibody bench_multibody_cars bench_state classify_references classify_robustness classify_flows)
  target_link_libraries(${target} PRIVATE snake_warnings PkgConfig::BULLET Eigen3::Eigen PkgConfig::FFTW3)
endforeach()
