# vsr-track: track a designated point through image files or a video.
find_package(OpenCV 4.6 REQUIRED COMPONENTS videoio)
vsr_add_executable(vsr-track SOURCES main.cpp
  LIBS vsrover::track vsrover::imageio vsrover::report vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json
       opencv_core opencv_imgproc opencv_videoio)
