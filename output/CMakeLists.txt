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
target_include_directories(snake_output PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(snake_output PRIVATE ${HDF5_INCLUDE_DIRS})
find_package(ZLIB REQUIRED)
target_link_libraries(snake_output PUBLIC snake_base ${HDF5_C_LIBRARIES} PRIVATE ZLIB::ZLIB)
target_compile_definitions(snake_output PRIVATE ${HDF5_DEFINITIONS})
