# libFuzzer targets for the three readers of untrusted files (scripts/fuzz.sh builds them with
# clang in build-fuzz/ and runs each for a set time from the seed corpus in fuzz/corpus/):
#   fuzz_toml  the config reader (sweeps/config/config_toml.cpp, sweeps/config/toml_limits.cpp)
#   fuzz_csv   the series CSV reader (sweeps/file/series_input.cpp)
#   fuzz_h5    the HDF5 reading layer (output/h5_file.cpp, output/h5_inspect.cpp) with the sweep schema
foreach(target fuzz_toml fuzz_csv fuzz_h5)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE snake_sweeps snake_warnings HDF5::HDF5 PkgConfig::TOMLPP)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
