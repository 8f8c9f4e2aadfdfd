# The Python module (docs/python.md, "Run from Python"): `import snakesweep` with
# PYTHONPATH=build/python, built from the same libraries when pybind11 is installed
# (scripts/setup.sh installs pybind11-dev for Debian's /usr/bin/python3).
set(PYBIND11_FINDPYTHON ON)
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy: not a python3 earlier on PATH
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "snakesweep: no pybind11 for ${Python_EXECUTABLE}: the Python module is not built (scripts/setup.sh)")
  return()
endif()

set(SNAKE_PY_PACKAGE ${PROJECT_BINARY_DIR}/python/snakesweep)
pybind11_add_module(_snakesweep NO_EXTRAS module.cpp bind_simulate.cpp bind_simulation.cpp bind_series.cpp bind_sweep.cpp bind_read.cpp)
target_include_directories(_snakesweep PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_snakesweep PRIVATE snake_sweeps snake_wheel snake_warnings)
set_target_properties(_snakesweep PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SNAKE_PY_PACKAGE})

# The package's Python files (python/snakesweep/).
set(SNAKE_PY_SOURCES __init__.py _toml.py _sweep.py _cli.py)
list(TRANSFORM SNAKE_PY_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/snakesweep/ OUTPUT_VARIABLE SNAKE_PY_SOURCE_PATHS)
# The package: its Python part copied beside the module, then its type stubs written from the
# parameter table (snakesweep._stubs(): one source for the keys, their units and help).
add_custom_command(TARGET _snakesweep POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${SNAKE_PY_SOURCE_PATHS} ${SNAKE_PY_PACKAGE}/
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python ${Python_EXECUTABLE} -c
          "import snakesweep; open('${SNAKE_PY_PACKAGE}/__init__.pyi', 'w').write(snakesweep._stubs())"
  COMMAND ${CMAKE_COMMAND} -E touch ${SNAKE_PY_PACKAGE}/py.typed
  COMMENT "The Python package snakesweep in ${SNAKE_PY_PACKAGE}"
  VERBATIM)
# Rebuilt when the package's Python changes.
set_property(TARGET _snakesweep APPEND PROPERTY LINK_DEPENDS ${SNAKE_PY_SOURCE_PATHS})

# cmake --install --prefix P: under P, as a virtual environment at P would have it
# (P/lib/python3.X/site-packages/snakesweep; PYTHONPATH=P/lib/python3.X/site-packages elsewhere).
set(SNAKESWEEP_PYTHON_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages/snakesweep
    CACHE STRING "Where cmake --install puts the Python package, under the prefix")
install(TARGETS _snakesweep LIBRARY DESTINATION ${SNAKESWEEP_PYTHON_DIR})
install(FILES ${SNAKE_PY_PACKAGE}/__init__.py ${SNAKE_PY_PACKAGE}/_toml.py ${SNAKE_PY_PACKAGE}/_sweep.py ${SNAKE_PY_PACKAGE}/_cli.py ${SNAKE_PY_PACKAGE}/__init__.pyi
              ${SNAKE_PY_PACKAGE}/py.typed DESTINATION ${SNAKESWEEP_PYTHON_DIR})
set(SNAKESWEEP_PYTHON_MODULE ON PARENT_SCOPE)
