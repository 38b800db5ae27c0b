# vsr-track-eval: the tracker against OpenCV (NCC, CSRT, KCF) and ViSP (vpTemplateTracker) on
# generated sequences with ground truth. The sequence generator and the peers are a static
# library, shared with the sequence test suite (tests/track).
find_package(OpenCV 4.6 REQUIRED COMPONENTS tracking video)
add_library(vsr_track_eval_lib STATIC sequences.cpp peers.cpp evaluation.cpp)
target_include_directories(vsr_track_eval_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vsr_track_eval_lib PRIVATE
  VSR_EVAL_DEFAULT_DATA_DIR="${CMAKE_SOURCE_DIR}/.cache/debian-data")
target_link_libraries(vsr_track_eval_lib
  PUBLIC vsrover::track vsrover::report opencv_core opencv_imgproc opencv_imgcodecs
         nlohmann_json::nlohmann_json
  PRIVATE opencv_tracking opencv_video visp_tt vsr_warnings)

vsr_add_executable(vsr-track-eval SOURCES main.cpp
  LIBS vsr_track_eval_lib vsr_app_common CLI11::CLI11)
