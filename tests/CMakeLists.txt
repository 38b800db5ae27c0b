# Suites that cross layers (sequence, closed-loop, multi-process) and the consumer test.
# tests/support is added from the top level, before the layers whose unit tests use it.

# find_package(vsrover) from a downstream project, against an installed copy of this build.
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DSANITIZE=${VSR_SANITIZE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer.find_package PROPERTIES LABELS "unit;install" TIMEOUT 600)

# The programs run as a user runs them.
add_subdirectory(cli)
add_subdirectory(dds)    # multi-process DDS suites: fail-safe, ROS 2 compatibility, world
add_subdirectory(track)  # tracker sequence suite and vsr-track CLI tests
add_subdirectory(servo)  # vsr-servo and vsr-launch: node rules, multi-process arrival and faults
add_subdirectory(closedloop)  # the controller on the simulated rover (closedloop label)
add_subdirectory(operator)    # the operator console: link, sequences, headless Chromium
