# calib/: the calibration programs and their tests: vsr-calibrate, and vsr-make-captures
# (real-texture boards with exactly known disparities, vsrover/stereo/synthetic_captures.h; the
# shipped set data/calib/twelve-targets is the simulator's, vsr-sim capture-calibration).
vsr_add_executable(vsr-make-captures SOURCES vsr-make-captures/main.cpp
  LIBS vsrover::stereo vsrover::report vsr_app_common CLI11::CLI11)

vsr_add_executable(vsr-calibrate
  SOURCES vsr-calibrate/main.cpp vsr-calibrate/calibration_plot.cpp
  LIBS vsrover::stereo vsrover::report vsr_app_common CLI11::CLI11)
target_compile_definitions(vsr-calibrate PRIVATE VSR_VERSION="${PROJECT_VERSION}")

if(VSR_BUILD_TESTS)
  vsr_add_test(calib_test SOURCES test/calibration_test.cpp
    LIBS vsrover::stereo vsrover::sim vsrover::imageio LABELS unit)
  target_compile_definitions(calib_test PRIVATE VSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vsr_add_test(calib_cli_test SOURCES test/cli_test.cpp
    LIBS vsrover::stereo nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(calib_cli_test PRIVATE VSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VSR_CALIBRATE="$<TARGET_FILE:vsr-calibrate>" VSR_RANGE="$<TARGET_FILE:vsr-range>"
    VSR_MAKE_CAPTURES="$<TARGET_FILE:vsr-make-captures>")
  add_dependencies(calib_cli_test vsr-calibrate vsr-range vsr-make-captures)
endif()
