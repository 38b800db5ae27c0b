# vsr-sim: the simulator from the command line, one subcommand per file (commands.h).
vsr_add_executable(vsr-sim
  SOURCES main.cpp render.cpp capture_calibration.cpp run.cpp batch.cpp
  LIBS vsrover::sim vsrover::report vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json
       vsrover::simrover)

if(VSR_BUILD_TESTS)
  vsr_add_test(vsr_sim_cli_test SOURCES test/cli_test.cpp
    LIBS nlohmann_json::nlohmann_json yaml-cpp LABELS unit)
  target_compile_definitions(vsr_sim_cli_test PRIVATE VSR_SIM="$<TARGET_FILE:vsr-sim>")
  add_dependencies(vsr_sim_cli_test vsr-sim)
endif()
