# Closed-loop suite: the vision-based controller on the simulated rover (short scenarios, well
# under a minute each on 2 cores). The simulated devices, the camera calibration and the Monte
# Carlo scenario generator have their unit tests beside the code (libvsrover/simrover/test).
vsr_add_test(closedloop_test
  SOURCES closed_loop_test.cpp
  LIBS vsrover::simrover
  LABELS closedloop TIMEOUT 240)
target_compile_definitions(closedloop_test PRIVATE
  VSR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")

# Every shipped scenario through the closed loop with the default controller, as a user runs it:
# `vsr-sim run FILE --check` exits 1 unless the rover arrived, stopped with the true range under
# 2 m and the designated point within 3 px (at 128x120) of the image centre (docs/control.md).
# One test per file (found at configure time), so ctest -j runs them side by side. The 45-60 m
# traverses take a minute or more each: they are also labelled slow (and start first).
set(_vsr_long_scenarios bumper_45m long_traverse table1_delayed)
file(GLOB _vsr_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenarios/*.yaml)
foreach(_file IN LISTS _vsr_scenarios)
  get_filename_component(_name ${_file} NAME_WE)
  add_test(NAME closedloop.scenario.${_name}
           COMMAND $<TARGET_FILE:vsr-sim> run ${_file} --check -q --no-plots)
  # `scenario`: whole traverses, run in the release pass (the sanitizer pass runs the library's
  # unit tests, scripts/test.sh).
  set(_labels closedloop scenario)
  if(_name IN_LIST _vsr_long_scenarios)
    list(APPEND _labels slow)
  endif()
  vsr_test_cost(_cost "${_labels}")
  set_tests_properties(closedloop.scenario.${_name} PROPERTIES LABELS "${_labels}" TIMEOUT 900
    COST ${_cost} ENVIRONMENT "VSR_DEBIAN_DATA_DIR=${VSR_DEBIAN_DATA_DIR}")
endforeach()
