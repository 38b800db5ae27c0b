# track/: vsrSignCorrelationTracker, the sign-correlation tracker as a ViSP tracker plugin
# (designate, track, refresh, roll/scale banks, foveal level, loss and search pattern).
vsr_add_layer(track
  SOURCES src/tracker_options.cpp src/tracker_yaml.cpp src/search_pattern.cpp
          src/patch_sampler.cpp src/template_levels.cpp src/level_search.cpp
          src/pose_refinement.cpp src/scale_history.cpp src/refresh_decision.cpp
          src/template_refresh.cpp src/reacquisition.cpp src/tracker_designation.cpp
          src/tracker_cycle.cpp src/sign_correlation_tracker.cpp
  DEPENDS vsrover::correlate vsrover::config vsr_ext_visp)

# The example of the header documentation: built in CI, and run as a test on a real texture.
add_executable(vsr_track_example examples/track_example.cpp)
target_link_libraries(vsr_track_example PRIVATE vsrover::track vsr_warnings)

if(VSR_BUILD_TESTS)
  vsr_add_test(track_test
    SOURCES test/options_test.cpp test/patch_sampler_test.cpp test/tracker_test.cpp
            test/search_pattern_test.cpp test/refresh_decision_test.cpp
    LIBS vsrover::track opencv_core opencv_imgproc LABELS unit)
  target_include_directories(track_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  add_test(NAME track.example COMMAND vsr_track_example)
  set_tests_properties(track.example PROPERTIES LABELS unit TIMEOUT 60)
endif()
