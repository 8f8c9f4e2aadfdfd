# A project of a snakesweep user, built against an installed prefix (tests/package/install_test.cmake):
# find_package(snakesweep) and its namespaced targets, nothing of the source tree.
cmake_minimum_required(VERSION 3.20)
project(snakesweep_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(snakesweep 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE snakesweep::engine snakesweep::classify)
# every installed header compiles on its own include path (no private header behind a public one)
add_library(every_header OBJECT every_header.cpp)
target_link_libraries(every_header PRIVATE snakesweep::sweeps snakesweep::wheel)
