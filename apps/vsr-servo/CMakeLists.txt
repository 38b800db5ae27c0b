# vsr-servo: the vision-based controller (vsr::control::ServoNode on VisualServo) as a DDS
# process, over the rover's DDS devices; designations in, servo status out, run-time parameters
# (node 'servo'), on-board command sequences (node 'sequence'). The node, the stale-frame filter
# and the sequences are library code (control/), their topics transport/.
# vsr_servo_node holds only the calibration of a simulated scenario's cameras now (vsr-launch,
# tests); it keeps its name until the simulated rover's calibration recipe replaces it. Not
# installed.
add_library(vsr_servo_node STATIC src/sim_calibration.cpp)
target_include_directories(vsr_servo_node PUBLIC include)
target_link_libraries(vsr_servo_node PUBLIC vsrover::sim vsrover::stereo PRIVATE vsr_warnings)
vsr_add_executable(vsr-servo SOURCES main.cpp
  LIBS vsrover::control vsrover::transport spdlog::spdlog vsr_app_dds)
