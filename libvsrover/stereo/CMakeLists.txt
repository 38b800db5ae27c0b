# stereo/: range correlator (left template along the right image's epipolar band), range models
# fitted with Ceres, relative-roll calibration, calibration files and capture sets.
vsr_add_layer(stereo
  SOURCES src/rotate.cpp src/range_correlator.cpp src/range_model.cpp src/range_fit.cpp
          src/roll.cpp src/capture_set.cpp src/calibration.cpp src/calibrate.cpp
          src/stereo_yaml.cpp src/synthetic_captures.cpp
  DEPENDS vsrover::correlate vsrover::config Eigen3::Eigen
  PRIVATE_DEPENDS vsrover::imageio vsrover::report Ceres::ceres yaml-cpp opencv_core opencv_imgproc
                  opencv_imgcodecs)

if(VSR_BUILD_TESTS)
  vsr_add_test(stereo_test
    SOURCES test/rotate_test.cpp test/range_model_test.cpp test/range_fit_test.cpp
            test/range_correlator_test.cpp test/capture_set_test.cpp test/calibration_file_test.cpp
            test/aloe_accuracy_test.cpp test/stereo_yaml_test.cpp
    LIBS vsrover::stereo opencv_core opencv_imgproc opencv_imgcodecs LABELS unit)
endif()
