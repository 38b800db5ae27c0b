# transport/: Cyclone DDS between the controller and the devices (docs/topics.md): IDL types in
# the DDS form of ROS 2 messages, QoS per topic, the built-in loopback configuration, typed RAII
# wrappers over the C API, the device servers (drive, pan-tilt, camera), the controller-side
# clients that implement the robot/ interfaces, and the skeleton of the DDS programs (start-up,
# logging through spdlog, the run loop, the device programs' world backend and serving).

# IDL -> C with idlc; the generated code is compiled once, into a static library.
set(_idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/idl)
set(_idl_files builtin_interfaces std_msgs geometry_msgs sensor_msgs rosgraph_msgs vsrover_msgs)
list(TRANSFORM _idl_files PREPEND ${_idl_dir}/vsrover/dds/)
list(TRANSFORM _idl_files APPEND .idl)
idlc_generate(TARGET vsr_transport_idl FILES ${_idl_files} BASE_DIR ${_idl_dir}
              INCLUDES ${_idl_dir} WARNINGS no-implicit-extensibility)
get_target_property(_idl_sources vsr_transport_idl INTERFACE_SOURCES)
set(_idl_c ${_idl_sources})
list(FILTER _idl_c INCLUDE REGEX "\\.c$")
set(_idl_h ${_idl_sources})
list(FILTER _idl_h INCLUDE REGEX "\\.h$")
add_library(vsrover_transport_msgs STATIC ${_idl_c})
add_library(vsrover::transport_msgs ALIAS vsrover_transport_msgs)
add_dependencies(vsrover_transport_msgs vsr_transport_idl_generate)
target_include_directories(vsrover_transport_msgs SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vsrover_transport_msgs PUBLIC CycloneDDS::ddsc)
# Compiled with the C compiler, not under the project's warning flags (generated code).
set_target_properties(vsrover_transport_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON
                      EXPORT_NAME transport_msgs)
install(TARGETS vsrover_transport_msgs EXPORT vsroverTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${_idl_h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vsrover/dds)

# The loopback configuration is compiled in from the shipped file (one text, no drift).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/config/cyclonedds-loopback.xml VSR_LOOPBACK_XML)
configure_file(src/loopback_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/loopback_config.cpp @ONLY)
install(FILES config/cyclonedds-loopback.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/vsrover)

vsr_add_layer(transport
  SOURCES src/participant.cpp ${CMAKE_CURRENT_BINARY_DIR}/loopback_config.cpp src/qos.cpp
          src/entity.cpp src/waitset.cpp src/messages.cpp src/topics.cpp src/parameters.cpp
          src/command_gate.cpp src/drive_server.cpp src/drive_client.cpp src/head_server.cpp
          src/head_client.cpp src/camera.cpp src/devices.cpp src/process.cpp
          src/servo_messages.cpp src/sequence_channel.cpp src/program.cpp src/device_program.cpp
          src/options_yaml.cpp
  DEPENDS vsrover::robot vsrover::config CycloneDDS::ddsc
  PRIVATE_DEPENDS "$<LINK_LIBRARY:WHOLE_ARCHIVE,vsrover_transport_msgs>" spdlog::spdlog)
# The generated types live inside vsrover::transport (whole archive: every descriptor, once);
# its users see their headers. Linking vsrover::transport_msgs as well would duplicate them.
target_include_directories(vsrover_transport SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)

if(VSR_BUILD_TESTS)
  vsr_add_test(transport_test
    SOURCES test/participant_test.cpp test/messages_test.cpp test/msg_files_test.cpp
            test/command_gate_test.cpp test/drive_server_test.cpp test/head_server_test.cpp
            test/camera_test.cpp test/parameters_test.cpp test/process_test.cpp
            test/sequence_channel_test.cpp
    LIBS vsrover::transport vsrover::devices LABELS unit TIMEOUT 120)
  # The command gate is private to the layer: its test reads the header from src/.
  target_include_directories(transport_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(transport_test PRIVATE
    VSR_TRANSPORT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
