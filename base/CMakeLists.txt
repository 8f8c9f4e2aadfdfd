# snake_base (base/): header-only basics for every library: constants, hashing, number
# formatting and JSON, spelling suggestions, thread counts, memory limits.
add_library(snake_base INTERFACE)
add_library(snakesweep::base ALIAS snake_base)
target_include_directories(snake_base INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
