# devices/: adapters that implement the robot/ interfaces for a device process: the image-file
# stereo camera and the ideal (kinematic) drive base and pan-tilt head. Real hardware adapters
# (V4L2/GStreamer cameras, a pan-tilt unit on a serial line) belong here too. No DDS: the device
# programs serve these through transport/.
vsr_add_layer(devices
  SOURCES src/file_camera.cpp src/kinematic_drive.cpp src/kinematic_pan_tilt.cpp
          src/kinematic_yaml.cpp
  DEPENDS vsrover::robot vsrover::config vsrover::core
  PRIVATE_DEPENDS vsrover::imageio)

if(VSR_BUILD_TESTS)
  vsr_add_test(devices_test
    SOURCES test/file_camera_test.cpp test/kinematic_drive_test.cpp
            test/kinematic_pan_tilt_test.cpp test/kinematic_yaml_test.cpp
    LIBS vsrover::devices opencv_core opencv_imgcodecs LABELS unit TIMEOUT 60)
endif()
