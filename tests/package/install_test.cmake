cmake_minimum_required(VERSION 3.20)  # IN_LIST and the policies of today
# cmake --install into a throw-away prefix, then a user's project built against it:
#   cmake -DBUILD=<build dir> -DSOURCE=<source dir> -DWORK=<scratch dir> -DVERSION=<x.y.z> -P install_test.cmake
# Checks: everything lands under the prefix (the install manifest); the public headers only
# (no engine/detail/, no private header); the package config of this version; the consumer
# (tests/package/consumer) configures with find_package(snakesweep), compiles every installed
# header on the installed include path, links snakesweep::engine and snakesweep::classify,
# simulates a run and classifies a series.
function(fail what)
  message(FATAL_ERROR "install test: ${what}")
endfunction()
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("${ARGN} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
file(STRINGS ${BUILD}/install_manifest.txt installed)
foreach(f ${installed})
  string(FIND "${f}" "${prefix}/" at)
  if(NOT at EQUAL 0)
    fail("${f} installed outside the prefix ${prefix}")
  endif()
endforeach()

file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
list(LENGTH headers n)
message(STATUS "install test: ${n} public headers installed")
foreach(h ${headers})
  if(h MATCHES "(^engine/detail/|^sweeps/cli/|^classify/testing/|h5_inspect\\.hpp$|toml_reader\\.hpp$|knn\\.hpp$)")
    fail("a private header installed: ${h}")
  endif()
  if(NOT h MATCHES "\\.hpp$")
    fail("not a header under include/: ${h}")
  endif()
endforeach()
foreach(h engine/simulation.hpp engine/parameters.hpp base/json.hpp engine/wheel/model.hpp classify/labels/classify.hpp
          output/h5_file.hpp sweeps/config/config.hpp sweeps/run/driver.hpp sweeps/file/sweep_schema.hpp)
  if(NOT h IN_LIST headers)
    fail("a public header missing: ${h}")
  endif()
endforeach()
foreach(f lib/cmake/snakesweep/snakesweepConfig.cmake lib/cmake/snakesweep/snakesweepConfigVersion.cmake
          lib/cmake/snakesweep/snakesweepTargets.cmake bin/snakesweep)
  if(NOT EXISTS ${prefix}/${f})
    fail("${f} not installed")
  endif()
endforeach()
file(STRINGS ${prefix}/lib/cmake/snakesweep/snakesweepConfigVersion.cmake v REGEX "PACKAGE_VERSION \"")
if(NOT v MATCHES "\"${VERSION}\"")
  fail("the package config's version is not ${VERSION}: ${v}")
endif()
run(${prefix}/bin/snakesweep --version)
if(NOT out MATCHES "${VERSION}")
  fail("the installed snakesweep --version says '${out}', not ${VERSION}")
endif()

# the user's project, beside the prefix, with one file that includes every installed header
file(COPY ${SOURCE}/tests/package/consumer/ DESTINATION ${WORK}/consumer)
set(every "// every public header of the installed snakesweep, each on its own include path\n")
foreach(h ${headers})
  string(APPEND every "#include \"${h}\"\n")
endforeach()
file(WRITE ${WORK}/consumer/every_header.cpp "${every}")
run(${CMAKE_COMMAND} -S ${WORK}/consumer -B ${WORK}/consumer/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/consumer/build -j2)
run(${WORK}/consumer/build/consumer)
message(STATUS "install test: the consumer says\n${out}")
if(NOT out MATCHES "simulated: [0-9]+ samples" OR NOT out MATCHES "a sine: periodic")
  fail("the consumer's output is not what it should be:\n${out}")
endif()

# the Python package (where it was built) under the prefix, importable from there
file(GLOB python_dirs ${prefix}/lib/python3*/site-packages/snakesweep)
if(python_dirs)
  get_filename_component(site ${python_dirs} DIRECTORY)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${site} /usr/bin/python3 -c
      "import snakesweep, os\nprint(snakesweep.__version__, os.path.dirname(snakesweep.__file__))")  # no ; in a CMake list
  if(NOT out MATCHES "^${VERSION} ${site}/snakesweep")
    fail("the installed Python package says '${out}' (wanted its version ${VERSION} from ${site})")
  endif()
endif()
