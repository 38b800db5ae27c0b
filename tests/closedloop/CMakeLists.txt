# Closed-loop suite: the vision-based controller on the simulated rover (short scenarios, well
# under a minute each on 2 cores), the simulated devices, the Monte Carlo scenario generator.
vsr_add_test(closedloop_test
  SOURCES closed_loop_test.cpp sim_devices_test.cpp monte_carlo_test.cpp
  LIBS vsr_closedloop
  LABELS closedloop TIMEOUT 240)
target_compile_definitions(closedloop_test PRIVATE
  VSR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
