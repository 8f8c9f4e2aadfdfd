# cmake --install BUILD --prefix P: the libraries with their public headers, the `snakesweep`
# executable, the Python package (where it is built) and a CMake package config, everything
# under P:
#   P/lib/libsnake_*.a, P/include/{base,engine,classify,output,sweeps}/..., P/bin/snakesweep,
#   P/lib/cmake/snakesweep/ (find_package(snakesweep): snakesweep::engine, ::wheel, ::classify,
#   ::output, ::sweeps, ::base), P/lib/python3.X/site-packages/snakesweep/.
# Private headers are not installed: engine/detail/ (Bullet behind the engine), output's
# h5_inspect.hpp (HDF5), the config reader's toml_reader.hpp (toml++), classify's kd-tree
# (classify/embedding/knn.hpp) and its testing room (fixtures, the benchmark flows), and the
# command line (sweeps/cli/).
include(CMakePackageConfigHelpers)

set(SNAKESWEEP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/snakesweep)
foreach(lib base engine wheel classify output sweeps)
  set_target_properties(snake_${lib} PROPERTIES EXPORT_NAME ${lib})
endforeach()
install(TARGETS snake_base snake_engine snake_wheel snake_classify snake_output snake_sweeps
        EXPORT snakesweepTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS snakesweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The public headers: every .hpp of the libraries' folders but the private ones.
foreach(dir base engine classify output sweeps)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir}
          FILES_MATCHING PATTERN "*.hpp"
          PATTERN "detail" EXCLUDE
          PATTERN "cli" EXCLUDE
          PATTERN "examples" EXCLUDE
          PATTERN "assets" EXCLUDE
          PATTERN "h5_inspect.hpp" EXCLUDE
          PATTERN "toml_reader.hpp" EXCLUDE
          PATTERN "knn.hpp" EXCLUDE
          PATTERN "testing" EXCLUDE)
endforeach()

install(EXPORT snakesweepTargets NAMESPACE snakesweep:: DESTINATION ${SNAKESWEEP_CMAKE_DIR})
set(SNAKESWEEP_WITH_MPI ${MPI_CXX_FOUND})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/snakesweepConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/snakesweepConfig.cmake
                              INSTALL_DESTINATION ${SNAKESWEEP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/snakesweepConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/snakesweepConfig.cmake ${PROJECT_BINARY_DIR}/snakesweepConfigVersion.cmake
        DESTINATION ${SNAKESWEEP_CMAKE_DIR})
