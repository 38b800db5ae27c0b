vsr_add_executable(vsr-range SOURCES main.cpp
  LIBS vsrover::stereo vsrover::imageio vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json opencv_core)
