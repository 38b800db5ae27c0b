# Test helpers. Unit tests live beside the code they test (libvsrover/<layer>/test/); sequence,
# closed-loop and multi-process suites live in tests/.
find_package(GTest REQUIRED)
include(GoogleTest)

# In the sanitizer tree test code compiles at -O0 while the library keeps -O1: a test runs once
# and spends its time in library calls, which the sanitizers instrument all the same, and a test
# file compiles in about 45 % of its -O1 time there. (A release tree keeps -O2 for tests: -O1
# saved no measurable build time there and made the unit tests 20 % slower.)
set(VSR_TEST_OPTIMIZATION "")
if(VSR_SANITIZE)
  set(VSR_TEST_OPTIMIZATION -O0)
endif()

# Every test file includes GoogleTest (most GoogleMock too): precompiled once per build tree, at
# the tests' level (a precompiled header serves only files compiled at its level).
vsr_add_pch_host(vsr_pch_tests
  HEADERS <gmock/gmock.h> <gtest/gtest.h> <algorithm> <cmath> <filesystem> <functional>
          <map> <memory> <sstream> <string> <vector>
  LIBS GTest::gmock)
if(TARGET vsr_pch_tests AND VSR_TEST_OPTIMIZATION)
  target_compile_options(vsr_pch_tests PRIVATE ${VSR_TEST_OPTIMIZATION})
endif()

# vsr_test_cost(<out-var> <labels>): the COST a test of these labels gets. ctest -j starts the
# costliest tests first; a fresh clone has no timings of earlier runs (Testing/Temporary), and
# without a cost the whole traverses, defined last, would start last and run alone at the end.
function(vsr_test_cost out labels)
  set(cost 0)
  if("slow" IN_LIST labels)
    set(cost 100)
  elseif("multiprocess" IN_LIST labels OR "scenario" IN_LIST labels)
    set(cost 40)
  elseif("closedloop" IN_LIST labels OR "sequence" IN_LIST labels)
    set(cost 20)
  endif()
  set(${out} ${cost} PARENT_SCOPE)
endfunction()

set(VSR_LIBRARY_DIR "${PROJECT_SOURCE_DIR}/libvsrover")
# What the sanitizer pass of scripts/test.sh builds (label "sanitize"); see vsr_add_test.
add_custom_target(vsr_sanitize_tests)

# vsr_add_test(<name> SOURCES ... [LIBS ...] [LABELS ...] [TIMEOUT s] [SANITIZE])
# LABELS: unit (fast, every build), sequence, closedloop, multiprocess, slow.
# SANITIZE: the sanitizer pass runs these tests too (label "sanitize", built by the target
# vsr_sanitize_tests). Every unit test of libvsrover/ is in it without saying so: the library holds
# every parser, reader, message check and server, so that pass need not compile the programs
# beyond the device processes whose hostile-input tests name SANITIZE.
function(vsr_add_test name)
  cmake_parse_arguments(ARG "SANITIZE" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main vsr_warnings)
  if(VSR_TEST_OPTIMIZATION)
    target_compile_options(${name} PRIVATE ${VSR_TEST_OPTIMIZATION})
  endif()
  vsr_reuse_pch(${name} vsr_pch_tests)
  if(NOT VSR_CORE_ONLY)
    target_link_libraries(${name} PRIVATE vsr_test_support)  # defined in tests/support
  else()
    # The embedded-core build has no OpenCV: only the header-only helpers of tests/support.
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  cmake_path(IS_PREFIX VSR_LIBRARY_DIR "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE _in_library)
  set(_sanitize OFF)
  if(ARG_SANITIZE OR (_in_library AND "unit" IN_LIST ARG_LABELS AND NOT "slow" IN_LIST ARG_LABELS))
    set(_sanitize ON)
    add_dependencies(vsr_sanitize_tests ${name})
  endif()
  vsr_test_cost(_cost "${ARG_LABELS}")
  set(_first_label "")
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 _first_label)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${_first_label}" TIMEOUT ${ARG_TIMEOUT} COST ${_cost}
    ENVIRONMENT "VSR_DEBIAN_DATA_DIR=${VSR_DEBIAN_DATA_DIR}")
  # gtest_discover_tests passes PROPERTIES on as one flat list: a second ENVIRONMENT entry
  # ("A=1;B=2") or a second label would become a property of its own name. So one variable only
  # (the ViSP images folder needs none: the core layer compiles in VSR_DEFAULT_VISP_IMAGES_DIR),
  # and the discovery sets the first label while a script ctest reads after the discovered tests
  # (the list <target>_TESTS the discovery defines) sets them all.
  if(_sanitize)
    list(APPEND ARG_LABELS sanitize)
  endif()
  list(LENGTH ARG_LABELS _label_count)
  if(_label_count GREATER 1)
    set(_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    vsr_write_if_changed("${_script}"
      "foreach(_t IN LISTS ${name}_TESTS)\n  set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"${ARG_LABELS}\")\nendforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_script}")
  endif()
endfunction()
