# simrover/: the simulated rover, the top layer. The rover's devices as robot/ interfaces over one
# vsr::sim::Simulator (the one set used in one process and by vsr-world), the one recipe for
# calibrating the simulated cameras, the closed loop in one process (the controller on those
# devices, its summary, telemetry and figures), Monte Carlo and scenario-file batches, and the
# world served over DDS (vsr-world: free-running or in lockstep time across processes). Depends on
# every layer it puts together.
vsr_add_layer(simrover
  SOURCES src/sim_devices.cpp src/sim_calibration.cpp
          src/closed_loop.cpp src/run_summary.cpp src/telemetry_rows.cpp src/loss_causes.cpp
          src/run_report.cpp src/run_outputs.cpp src/plots.cpp
          src/batch.cpp src/lockstep.cpp src/world.cpp src/world_publishers.cpp
  DEPENDS vsrover::control vsrover::sim vsrover::stereo vsrover::report vsrover::transport
          nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS yaml-cpp)

if(VSR_BUILD_TESTS)
  vsr_add_test(simrover_test
    SOURCES test/sim_devices_test.cpp test/sim_calibration_test.cpp test/monte_carlo_test.cpp
            test/lockstep_test.cpp test/world_test.cpp test/run_options_test.cpp
    LIBS vsrover::simrover vsrover::devices LABELS unit TIMEOUT 120)
  # The DDS test domain and namespace of the transport layer's tests.
  target_include_directories(simrover_test PRIVATE ${PROJECT_SOURCE_DIR}/libvsrover/transport/test)

  # The servo node and on-board sequences on the simulated rover in this process, without DDS:
  # what vsr-servo does with designations, parameters, restarts and sequences. Each drives the
  # rover for tens of simulated seconds (3 to 15 s here), so closedloop, not unit.
  vsr_add_test(simrover_node_test
    SOURCES test/servo_node_test.cpp test/sequence_test.cpp
    LIBS vsrover::simrover LABELS closedloop TIMEOUT 300)
  target_compile_definitions(simrover_node_test PRIVATE
    VSR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
endif()
