vsr_add_executable(vsr-demo SOURCES main.cpp
  LIBS vsrover::report vsrover::correlate vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json
       opencv_imgproc)
