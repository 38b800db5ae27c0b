# vsr-servo: the vision-based controller (vsr::control::VisualServo) as a DDS process, over the
# rover's DDS devices; designations in, servo status out, run-time parameters (node 'servo').
# vsr_servo_node is the node logic without DDS (designation rules, parameters, status), shared
# with the tests; not installed.
add_library(vsr_servo_node STATIC src/servo_node.cpp src/sequence.cpp
                                  src/sequence_channel.cpp src/fresh_camera.cpp)
target_include_directories(vsr_servo_node PUBLIC include)
target_link_libraries(vsr_servo_node PUBLIC vsrover::control vsrover::transport vsrover::sim
                                            vsrover::stereo
                                     PRIVATE yaml-cpp spdlog::spdlog vsr_warnings)
vsr_add_executable(vsr-servo SOURCES main.cpp LIBS vsr_servo_node vsr_dds_app)
