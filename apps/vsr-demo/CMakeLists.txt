# vsr-demo: the README's main job, the simulated traverse (vision-based controller on the
# simulated rover, docs/control.md).
vsr_add_executable(vsr-demo SOURCES main.cpp
  LIBS vsrover::simrover vsr_app_common CLI11::CLI11)
