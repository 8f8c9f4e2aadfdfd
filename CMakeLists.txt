cmake_minimum_required(VERSION 3.20)
# The one version (set here only): the CLI's --version, a file's program_version, Python's
# __version__ and the installed package config (snakesweepConfigVersion.cmake).
project(snakesweep VERSION 0.2.0 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# No -ffast-math: results must be bit-reproducible across runs and thread counts.
# The warnings, through an INTERFACE target that every target of the project links privately
# (not a global flag: a project that adds snakesweep as a subdirectory keeps its own).
add_library(snake_warnings INTERFACE)
target_compile_options(snake_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

option(SNAKESWEEP_BUILD_TESTS "Build the Catch2 tests" ON)
if(DEFINED SNAKESWEEP_TESTS)  # the option's former name, taken once
  set(SNAKESWEEP_BUILD_TESTS ${SNAKESWEEP_TESTS} CACHE BOOL "Build the Catch2 tests" FORCE)
  unset(SNAKESWEEP_TESTS CACHE)
endif()
option(SNAKESWEEP_BUILD_BENCH "Build the benchmarks and the classifier's measuring programs (bench/)" ON)
option(SNAKESWEEP_BUILD_PYTHON "Build the Python module where pybind11 is found" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer for the project's code (scripts/test.sh --sanitize).
option(SNAKESWEEP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SNAKESWEEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (clang only; scripts/fuzz.sh builds them in build-fuzz/): fuzz/. The
# libraries get the fuzzer's coverage hooks and the sanitizers.
option(SNAKESWEEP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(SNAKESWEEP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
# Debian ships Bullet twice; the double-precision build is the one we want for
# long chaotic trajectories and exact state save/restore.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)  # HDF5::HDF5
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(Threads REQUIRED)
find_package(Boost 1.66 REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# OpenMPI is optional: without it `snakesweep run` uses the cores of one machine.
find_package(MPI COMPONENTS CXX)

# The libraries go into the Python module (a shared object) too: position-independent code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_subdirectory(base)
add_subdirectory(engine)
add_subdirectory(output)
add_subdirectory(classify)
add_subdirectory(sweeps)
if(SNAKESWEEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SNAKESWEEP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# cmake --install: libraries, public headers, the executable, the package config (cmake/).
include(cmake/install.cmake)

if(SNAKESWEEP_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SNAKESWEEP_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  enable_testing()
  add_subdirectory(tests)
endif()
