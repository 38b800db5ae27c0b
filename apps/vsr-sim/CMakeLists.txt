# vsr-sim: the simulator from the command line, one subcommand per file (commands.h).
vsr_add_executable(vsr-sim
  SOURCES main.cpp render.cpp capture_calibration.cpp
  LIBS vsrover::sim vsrover::report vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json)
