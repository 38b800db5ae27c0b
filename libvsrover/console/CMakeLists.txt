# console/: the operator console without its web page (docs/operator.md): the link to the rover
# with its uplink and downlink delay lines, the DDS side that reads the rover's topics and writes
# its commands, the console's view of the rover (state, log, latest images, telemetry), the
# commands (designations, parameters, sequences, look-around, emergency stop) with the
# operator's notices of what became of them, and the scripted operator of delayed runs.
# vsr-operator serves it over HTTP.
vsr_add_layer(console
  SOURCES src/link.cpp src/jpeg.cpp src/rover_link.cpp src/rover_view.cpp src/notices.cpp
          src/console.cpp src/commands.cpp src/scripted_operator.cpp
  DEPENDS vsrover::transport nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS vsrover::imageio yaml-cpp opencv_core opencv_imgcodecs)

if(VSR_BUILD_TESTS)
  vsr_add_test(console_test
    SOURCES test/link_test.cpp test/rover_view_test.cpp test/commands_test.cpp
            test/scripted_operator_test.cpp test/jpeg_test.cpp
    LIBS vsrover::console vsrover::control vsrover::devices LABELS unit TIMEOUT 120)
  # The DDS test domain and namespace of the transport layer's tests.
  target_include_directories(console_test PRIVATE ${PROJECT_SOURCE_DIR}/libvsrover/transport/test)
  # jpeg_test.cpp tests the layer's private JPEG helpers (src/jpeg.h).
  target_include_directories(console_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
