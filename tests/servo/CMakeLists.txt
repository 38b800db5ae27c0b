# vsr-servo and vsr-launch across processes (multiprocess): the paper's 8.5 m scenario across
# processes to arrival through vsr-launch, the launcher's teardown, kill -9 of the servo
# mid-traverse, and the whole loop's faults mid-traverse (camera frames dropped, delayed and
# stalled; the pan-tilt process restarted; duplicate and late messages). Each multi-process
# test starts what it needs with posix_spawn on the loopback interface, in a random domain and
# its own namespace (tests/dds/harness.h, rover_set.h), and ends it by process id. The servo
# node's rules in one process are tested beside the code (libvsrover/simrover/test), whose
# scenario and calibration helpers these tests share.
vsr_add_test(servo_multiprocess_test
  SOURCES launch_test.cpp fault_test.cpp loop_faults_test.cpp
  LIBS vsrover::simrover vsrover::transport nlohmann_json::nlohmann_json
  LABELS multiprocess TIMEOUT 600)
target_include_directories(servo_multiprocess_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/dds
                           ${PROJECT_SOURCE_DIR}/libvsrover/simrover/test)
target_compile_definitions(servo_multiprocess_test PRIVATE
  VSR_WORLD_EXE="$<TARGET_FILE:vsr-world>" VSR_DRIVE_EXE="$<TARGET_FILE:vsr-drive>"
  VSR_PANTILT_EXE="$<TARGET_FILE:vsr-pantilt>" VSR_CAMERA_EXE="$<TARGET_FILE:vsr-camera>"
  VSR_SERVO_EXE="$<TARGET_FILE:vsr-servo>" VSR_LAUNCH_EXE="$<TARGET_FILE:vsr-launch>"
  VSR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
add_dependencies(servo_multiprocess_test vsr-world vsr-drive vsr-pantilt vsr-camera vsr-servo
                 vsr-launch)
