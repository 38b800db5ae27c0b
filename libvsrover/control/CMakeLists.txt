# control/: the vision-based controller on the robot/ interfaces: gaze fixation (ViSP vpServo
# IBVS on the pan-tilt Jacobian), drive law and stop, supervisor state machine, command limits,
# the servo that runs them on a tracker and a stereo range (docs/control.md), and the servo as a
# node: operator designations and parameters, the stale-frame filter, on-board command
# sequences (docs/operator.md). Never depends on sim/ or transport/: the same controller runs in
# one process or across DDS.
vsr_add_layer(control
  SOURCES src/head_geometry.cpp src/gaze.cpp src/drive_law.cpp src/supervisor.cpp
          src/command_limiter.cpp src/servo.cpp src/control_yaml.cpp src/fresh_frame_camera.cpp
          src/servo_node.cpp src/sequence.cpp
  DEPENDS vsrover::robot vsrover::track vsrover::stereo vsrover::config vsr_ext_visp
  PRIVATE_DEPENDS yaml-cpp visp_vs visp_visual_features visp_robot)

if(VSR_BUILD_TESTS)
  vsr_add_test(control_test
    SOURCES test/head_geometry_test.cpp test/gaze_test.cpp test/drive_law_test.cpp
            test/supervisor_test.cpp test/command_limiter_test.cpp test/control_yaml_test.cpp
            test/servo_test.cpp test/fresh_frame_camera_test.cpp test/sequence_parse_test.cpp
    LIBS vsrover::control yaml-cpp opencv_core opencv_imgproc LABELS unit)
endif()
