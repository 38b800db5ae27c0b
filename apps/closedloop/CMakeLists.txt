# vsr_closedloop: the controller on the simulated rover in one process (sim devices over
# vsr::sim::Simulator, the run, its summary/telemetry/plots, Monte Carlo batches). Shared by
# vsr-sim run/batch, vsr-demo and the closed-loop tests; a static library, not installed.
add_library(vsr_closedloop STATIC src/sim_devices.cpp src/closed_loop.cpp src/plots.cpp
                                  src/batch.cpp)
target_include_directories(vsr_closedloop PUBLIC include)
target_link_libraries(vsr_closedloop PUBLIC vsrover::control vsrover::sim vsrover::stereo
                                            vsrover::report nlohmann_json::nlohmann_json
                                     PRIVATE yaml-cpp vsr_warnings)
