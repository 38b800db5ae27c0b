# Tracker suites: the sequence suite on vsr-track-eval's generated sequences (label "sequence";
# CI-sized: about 20 s) and command-line tests of vsr-track and vsr-track-eval.
vsr_add_test(track_sequence_test SOURCES track_sequence_test.cpp
  LIBS vsrover::trackeval opencv_imgproc LABELS sequence TIMEOUT 600)

# vsr_track_cli_test(<name> RC <n> [STDOUT <regex>] [STDERR <regex>] [FILE <path>] COMMAND ...):
# like tests/cli's vsr_cli_test, with its runner script.
function(vsr_track_cli_test name)
  cmake_parse_arguments(ARG "" "RC;STDOUT;STDERR;FILE" "COMMAND" ${ARGN})
  set(defs -DEXPECT_RC=${ARG_RC})
  foreach(k STDOUT STDERR FILE)
    if(DEFINED ARG_${k})
      list(APPEND defs "-DEXPECT_${k}=${ARG_${k}}")
    endif()
  endforeach()
  string(JOIN "|" command ${ARG_COMMAND})
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${defs}
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/run_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS "unit;cli" TIMEOUT 180
    ENVIRONMENT "VSR_DEBIAN_DATA_DIR=${VSR_DEBIAN_DATA_DIR}")
endfunction()

set(_cube "${VSR_VISP_IMAGES_DIR}/cube")
set(_out "${CMAKE_CURRENT_BINARY_DIR}")
vsr_write_if_changed(${_out}/bad_track.yaml "track:\n  refresh: {evry_n: 3}\n")

# A real sequence (visp-images-data "cube": a camera moving over a poster): the point beside the
# cube is held through all 80 frames. Where it is, frame by frame, is checked against the
# poster's homography by track_real_video_test (VsrTrackCsvFollowsThePosterPoint reads this CSV).
vsr_track_cli_test(vsr-track.cube RC 0 STDOUT "\"frames\": 80[^}]*\"lost_or_searching\": 0"
  FILE ${_out}/cube_track.csv
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/image.*.pgm --out ${_out}/cube_track.csv
          --json)
set_tests_properties(cli.vsr-track.cube PROPERTIES FIXTURES_SETUP cube_track_csv)

# The tracker and vsr-track on the real "cube" video against an independent reference (SIFT +
# RANSAC homographies of the poster plane): position on every frame, not only "not lost".
find_package(OpenCV 4.6 REQUIRED COMPONENTS features2d calib3d)
add_executable(track_real_video_test real_video_test.cpp)
target_link_libraries(track_real_video_test PRIVATE vsrover::track vsr_test_support opencv_imgproc
                      opencv_features2d opencv_calib3d GTest::gtest_main vsr_warnings)
gtest_discover_tests(track_real_video_test DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "unit" TIMEOUT 300 FIXTURES_REQUIRED cube_track_csv
  ENVIRONMENT "VSR_DEBIAN_DATA_DIR=${VSR_DEBIAN_DATA_DIR}")
target_compile_definitions(track_real_video_test PRIVATE
  VSR_CUBE_TRACK_CSV="${_out}/cube_track.csv")
vsr_track_cli_test(vsr-track.overlay RC 0 STDOUT "^frame,file,x,y,score,state" FILE ${_out}/ov/frame_00004.png
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/image.000[0-4].pgm --overlay ${_out}/ov)
vsr_track_cli_test(vsr-track.paper-preset RC 0 STDOUT "\n4,[^\n]*,tracking,"
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 --preset paper ${_cube}/image.000[0-4].pgm)
vsr_track_cli_test(vsr-track.no-frames RC 1 STDERR "no file matches"
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/*.jpg)
vsr_track_cli_test(vsr-track.border RC 1 STDERR "too close to the border.*designate inside"
  COMMAND $<TARGET_FILE:vsr-track> --init 3,3 ${_cube}/image.000[0-2].pgm)
vsr_track_cli_test(vsr-track.bad-config RC 1 STDERR "bad_track.yaml:2.*evry_n"
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/image.000[0-2].pgm
          --config ${_out}/bad_track.yaml)
vsr_track_cli_test(vsr-track-eval.smoke RC 0 STDOUT "\"goal\"" FILE ${_out}/eval_smoke.png
  COMMAND $<TARGET_FILE:vsr-track-eval> --per-set 1 --frames 12 --trackers sign-default,opencv-ncc-128
          --json --plot ${_out}/eval_smoke.png)
