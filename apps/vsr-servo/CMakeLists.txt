# vsr-servo: the vision-based controller (vsr::control::ServoNode on VisualServo) as a DDS
# process, over the rover's DDS devices; designations in, servo status out, run-time parameters
# (node 'servo'), on-board command sequences (node 'sequence'). The node, the stale-frame filter
# and the sequences are library code (control/), their topics transport/; this folder is the
# program's wiring only.
vsr_add_executable(vsr-servo SOURCES main.cpp
  LIBS vsrover::control vsrover::transport spdlog::spdlog vsr_app_dds)
