# Test helpers. Unit tests live beside the code they test (libvsrover/<layer>/test/); sequence,
# closed-loop and multi-process suites live in tests/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every test file includes GoogleTest (most GoogleMock too): precompiled once per build tree.
vsr_add_pch_host(vsr_pch_tests
  HEADERS <gmock/gmock.h> <gtest/gtest.h> <algorithm> <cmath> <filesystem> <functional>
          <map> <memory> <sstream> <string> <vector>
  LIBS GTest::gmock)

# vsr_add_test(<name> SOURCES ... [LIBS ...] [LABELS ...] [TIMEOUT s])
# LABELS: unit (fast, every build), sequence, closedloop, multiprocess, slow.
function(vsr_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest_main vsr_warnings)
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
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "VSR_DEBIAN_DATA_DIR=${VSR_DEBIAN_DATA_DIR}")
  # One variable only: gtest_discover_tests flattens PROPERTIES into one list, so a second
  # "A=1;B=2" entry would become a property named B=2. The ViSP images folder needs none: the
  # core layer compiles in the configured one (VSR_DEFAULT_VISP_IMAGES_DIR).
endfunction()
