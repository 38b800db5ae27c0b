vsr_add_executable(vsr-match SOURCES main.cpp
  LIBS vsrover::config vsrover::imageio vsrover::report vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json)
