cmake_minimum_required(VERSION 3.20)  # the policies of today (GLOB_RECURSE does not follow symlinks)
# The architecture's rules (docs/architecture.md), checked on the sources:
#   1. classify/ and output/ know neither Bullet nor the engine nor sweeps (base/,
#      header-only basics, is for every library); base/ includes nothing of the project but base/;
#   2. engine/ never includes sweeps/, classify/ or output/; engine/wheel/ and base/
#      never include Bullet or the Bullet engine's headers;
#   3. engine/detail/ headers are included only from engine/ and tests/engine/ (and bench/);
#   4. nothing includes sweeps/cli/ but sweeps/cli/ itself;
#   4a. sweeps/ is in rooms, and a room includes only the rooms below it:
#       studies < config < file < run < report < cli (studies/ knows no other room); no
#       source lies directly in sweeps/;
#   4b. classify/ likewise: signal < embedding < exponents < model_tests < labels < testing;
#       its kd-tree (embedding/knn.hpp) is included only inside classify/ (and by its tests);
#       testing/ (fixtures and the benchmark's flows) only by testing/, tests/ and bench/;
#   5. bench/ and the libraries include nothing from tests/;
#   6. comments and docs cite no design document outside this repository;
#   7. every public header says what its functions throw (a line "// Errors: ..." in its
#      first comment; engine/detail/, output/h5_inspect.hpp and sweeps/cli/ are private);
#   8. the tests mirror the sources: no test lies in a folder the sources do not have, and a
#      test program is named for its file (tests/a/b/test_c.cpp: test_a_b_c).
# Run: cmake -DROOT=<source dir> -P tests/layout_check.cmake
set(errors "")
file(GLOB_RECURSE sources RELATIVE ${ROOT}
     ${ROOT}/base/*.hpp ${ROOT}/engine/*.hpp ${ROOT}/engine/*.cpp ${ROOT}/classify/*.hpp ${ROOT}/classify/*.cpp
     ${ROOT}/output/*.hpp ${ROOT}/output/*.cpp ${ROOT}/sweeps/*.hpp ${ROOT}/sweeps/*.cpp
     ${ROOT}/tests/*.hpp ${ROOT}/tests/*.cpp ${ROOT}/bench/*.cpp)

# The rooms of sweeps/ and of classify/, lowest first.
set(rooms studies config file run report cli)
set(classify_rooms signal embedding exponents model_tests labels testing)

function(forbid file pattern why)
  file(STRINGS ${ROOT}/${file} hits REGEX "${pattern}")
  if(hits)
    list(GET hits 0 first)
    set(errors "${errors}\n  ${file}: ${why}: ${first}" PARENT_SCOPE)
  endif()
endfunction()

# A library in rooms (sweeps/, classify/): no source directly in it, only its rooms, and a room
# includes only the rooms below it.
function(check_rooms file folder room_list)
  string(REPLACE ";" " < " text "${room_list}")
  if(file MATCHES "^${folder}/[^/]+\\.(hpp|cpp)$")
    set(errors "${errors}\n  ${file}: ${folder}/ holds rooms (${text}), no sources of its own" PARENT_SCOPE)
  elseif(file MATCHES "^${folder}/([a-z_]+)/")
    set(room ${CMAKE_MATCH_1})
    list(FIND room_list ${room} rank)
    if(rank LESS 0)
      set(errors "${errors}\n  ${file}: ${room} is not one of the rooms of ${folder}/ (${text})" PARENT_SCOPE)
      return()
    endif()
    math(EXPR above "${rank} + 1")
    list(LENGTH room_list n_rooms)
    if(above LESS n_rooms)
      list(SUBLIST room_list ${above} -1 higher)
      string(REPLACE ";" "|" higher_re "${higher}")
      forbid(${file} "#include \"${folder}/(${higher_re})/" "${folder}/${room}/ may include only the rooms below it (${text})")
      set(errors "${errors}" PARENT_SCOPE)
    endif()
  endif()
endfunction()

foreach(f ${sources})
  if(f MATCHES "^(classify|output)/")
    forbid(${f} "#include [<\"](bt[A-Z]|btBullet|engine/|sweeps/)" "classify/ and output/ must not know Bullet, the engine or sweeps (base/ is for everyone)")
  endif()
  if(f MATCHES "^base/")
    forbid(${f} "#include \"(engine|classify|output|sweeps)/" "base/ is below every library: it includes only base/")
  endif()
  check_rooms(${f} classify "${classify_rooms}")
  if(NOT f MATCHES "^(classify|tests/classify)/")
    forbid(${f} "#include \"classify/embedding/knn\\.hpp" "the kd-tree is private to classify/")
  endif()
  if(NOT f MATCHES "^(classify/testing|tests|bench)/")
    forbid(${f} "#include \"classify/testing/" "classify/testing/ holds fixtures and the benchmark's flows: for tests and bench only")
  endif()
  if(f MATCHES "^engine/")
    forbid(${f} "#include \"(sweeps|classify|output)/" "engine/ must not include the libraries built on it")
  endif()
  if(f MATCHES "^(engine/wheel|base)/" OR f MATCHES "^engine/force_law.hpp$")
    forbid(${f} "#include [<\"](bt[A-Z]|btBullet|engine/detail/|engine/simulation)" "the wheel theory and the basics must not know Bullet")
  endif()
  if(NOT f MATCHES "^(engine|tests/engine|bench)/")
    forbid(${f} "#include \"engine/detail/" "engine/detail/ is private to the engine")
  endif()
  if(NOT f MATCHES "^(sweeps/cli/|tests/support/cli_forkserver\\.cpp$)")
    forbid(${f} "#include \"sweeps/cli/" "sweeps/cli/ is the executable (and the tests' fork server of its main) only")
  endif()
  check_rooms(${f} sweeps "${rooms}")
  if(NOT f MATCHES "^tests/")
    forbid(${f} "#include \"tests/" "only tests include tests/")
  endif()
endforeach()

foreach(f ${sources})
  if(f MATCHES "\\.hpp$" AND f MATCHES "^(base|engine|classify|output|sweeps)/" AND
     NOT f MATCHES "^(engine/detail/|sweeps/cli/|output/h5_inspect\\.hpp$)")
    file(STRINGS ${ROOT}/${f} has_errors REGEX "^// Errors: ")
    if(NOT has_errors)
      set(errors "${errors}\n  ${f}: a public header without its '// Errors: ...' line (what its functions throw)")
    endif()
  endif()
endforeach()

# 8. the tests mirror the sources
foreach(f ${sources})
  if(f MATCHES "^tests/(.+)/test_([a-z0-9_]+)\\.cpp$")
    set(dir ${CMAKE_MATCH_1})
    if(NOT IS_DIRECTORY ${ROOT}/${dir} AND NOT dir MATCHES "^(scripts|python|docs|package)")
      set(errors "${errors}\n  ${f}: tests/${dir}/ mirrors no source folder ${dir}/")
    endif()
  endif()
endforeach()

# ... and a test program is named for its file: tests/a/b/test_c.cpp is test_a_b_c
file(STRINGS ${ROOT}/tests/CMakeLists.txt test_lines REGEX "^snake_test\\(")
foreach(line ${test_lines})
  if(line MATCHES "^snake_test\\(([a-z0-9_]+) +(\"[^\"]*\"|[^ ]+) +([a-z0-9_/]+)\\.cpp")
    set(name ${CMAKE_MATCH_1})
    set(source ${CMAKE_MATCH_3})
    string(REGEX REPLACE "/test_([a-z0-9_]+)$" "/\\1" path "${source}")
    string(REPLACE "/" "_" path "${path}")
    if(NOT name STREQUAL "test_${path}")
      set(errors "${errors}\n  tests/CMakeLists.txt: ${name} tests ${source}.cpp: name it test_${path}")
    endif()
  endif()
endforeach()

file(GLOB_RECURSE texts RELATIVE ${ROOT} ${ROOT}/*.md ${ROOT}/base/* ${ROOT}/engine/* ${ROOT}/classify/* ${ROOT}/output/*
     ${ROOT}/sweeps/* ${ROOT}/scripts/* ${ROOT}/tests/*.cpp ${ROOT}/bench/*)
foreach(f ${texts})
  if(f MATCHES "^build" OR f MATCHES "layout_check.cmake$")
    continue()
  endif()
  forbid(${f} "DESIGN\\.md" "cites a design document that is not in this repository")
endforeach()

if(errors)
  message(FATAL_ERROR "layout check failed:${errors}")
endif()
list(LENGTH sources n)
message(STATUS "layout check: ${n} source files follow the rules")
