add_library(snake_output
  atomic_file.cpp
  chunk_pack.cpp
  h5_atomic_driver.cpp
  h5_file.cpp
  h5_inspect.cpp
  h5_probe.cpp
  input_file.cpp
  output_file.cpp
  run_data.cpp
)
add_library(snakesweep::output ALIAS snake_output)
find_package(ZLIB REQUIRED)
# HDF5 only inside (output/h5_inspect.hpp, the one header that includes it, is private)
target_link_libraries(snake_output PUBLIC snake_base PRIVATE HDF5::HDF5 ZLIB::ZLIB $<BUILD_INTERFACE:snake_warnings>)
