# calib/: the calibration app (vsr-calibrate), the interim real-texture capture-set generator
# (vsr-make-captures: pinhole-relation boards with exactly known disparities; the shipped set
# data/calib/twelve-targets is the simulator's, vsr-sim capture-calibration) and their tests.
if(DEFINED VSR_DEBIAN_DATA_DIR)
  set(_vsr_calib_data_dir "${VSR_DEBIAN_DATA_DIR}")
else()
  set(_vsr_calib_data_dir "${CMAKE_SOURCE_DIR}/.cache/debian-data")
endif()

add_library(vsr_capture_synth STATIC synth/src/synthetic_captures.cpp)
target_include_directories(vsr_capture_synth PUBLIC synth/include)
target_link_libraries(vsr_capture_synth PUBLIC vsrover::stereo
                                        PRIVATE opencv_core opencv_imgproc opencv_imgcodecs vsr_warnings)
target_compile_definitions(vsr_capture_synth PRIVATE
  VSR_CALIB_DEFAULT_DATA_DIR="${_vsr_calib_data_dir}")
set_target_properties(vsr_capture_synth PROPERTIES POSITION_INDEPENDENT_CODE ON)

vsr_add_executable(vsr-make-captures SOURCES vsr-make-captures/main.cpp
  LIBS vsr_capture_synth vsr_app_common CLI11::CLI11)

vsr_add_executable(vsr-calibrate
  SOURCES vsr-calibrate/main.cpp vsr-calibrate/calibration_plot.cpp
  LIBS vsrover::stereo vsrover::report vsr_app_common CLI11::CLI11)
target_compile_definitions(vsr-calibrate PRIVATE VSR_VERSION="${PROJECT_VERSION}")

if(VSR_BUILD_TESTS)
  vsr_add_test(calib_test SOURCES test/calibration_test.cpp
    LIBS vsr_capture_synth vsrover::stereo vsrover::sim LABELS unit)
  target_compile_definitions(calib_test PRIVATE VSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vsr_add_test(calib_cli_test SOURCES test/cli_test.cpp
    LIBS vsrover::stereo nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(calib_cli_test PRIVATE VSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VSR_CALIBRATE="$<TARGET_FILE:vsr-calibrate>" VSR_RANGE="$<TARGET_FILE:vsr-range>"
    VSR_MAKE_CAPTURES="$<TARGET_FILE:vsr-make-captures>")
  add_dependencies(calib_cli_test vsr-calibrate vsr-range vsr-make-captures)
endif()
