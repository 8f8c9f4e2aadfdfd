add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE snake_engine)

add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE snake_sweeps)

add_executable(bench_wheel bench_wheel.cpp)
target_link_libraries(bench_wheel PRIVATE snake_wheel)

add_executable(bench_classify bench_classify.cpp)
target_link_libraries(bench_classify PRIVATE snake_classify)
target_include_directories(bench_classify PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(bench_multibody bench_multibody.cpp)
target_link_libraries(bench_multibody PRIVATE snake_engine)

add_executable(bench_state bench_state.cpp)
target_link_libraries(bench_state PRIVATE snake_engine)
