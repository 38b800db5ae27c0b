# Multi-process DDS suites (label multiprocess): each test starts the vsrover processes it needs
# with posix_spawn, on the loopback interface, in a random domain and its own namespace, and
# ends them by process id. Program paths come from the build.
set(_dds_programs
  VSR_DRIVE_EXE="$<TARGET_FILE:vsr-drive>" VSR_PANTILT_EXE="$<TARGET_FILE:vsr-pantilt>"
  VSR_CAMERA_EXE="$<TARGET_FILE:vsr-camera>" VSR_WORLD_EXE="$<TARGET_FILE:vsr-world>"
  VSR_DDS_EXE="$<TARGET_FILE:vsr-dds>"
  VSR_LOOPBACK_XML="${PROJECT_SOURCE_DIR}/libvsrover/transport/config/cyclonedds-loopback.xml"
  VSR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")

vsr_add_test(dds_failsafe_test
  SOURCES drive_failsafe_test.cpp pantilt_test.cpp camera_test.cpp missing_world_test.cpp
          parameters_process_test.cpp
  LIBS vsrover::transport opencv_imgcodecs opencv_imgproc LABELS multiprocess TIMEOUT 120
  SANITIZE)  # the device processes under hostile and faulty input, sanitized too
target_compile_definitions(dds_failsafe_test PRIVATE ${_dds_programs})
add_dependencies(dds_failsafe_test vsr-drive vsr-pantilt vsr-camera vsr-dds)

# The ROS 2 side of this test uses only Cyclone's C API and the generated types (which live in
# vsrover::transport; its process helper starts the programs).
vsr_add_test(dds_ros2_compat_test
  SOURCES ros2_compat_test.cpp
  LIBS vsrover::transport LABELS multiprocess TIMEOUT 120)
target_compile_definitions(dds_ros2_compat_test PRIVATE ${_dds_programs})
add_dependencies(dds_ros2_compat_test vsr-drive vsr-pantilt)

vsr_add_test(dds_world_test
  SOURCES world_test.cpp
  LIBS vsrover::transport LABELS multiprocess TIMEOUT 180)
target_compile_definitions(dds_world_test PRIVATE ${_dds_programs})
add_dependencies(dds_world_test vsr-world vsr-drive vsr-pantilt vsr-camera)
