# vsr-launch: starts vsr-world, vsr-drive, vsr-pantilt, vsr-camera and vsr-servo on loopback for
# a scenario (posix_spawn, one log per process), designates its target, waits for arrival and
# tears the set down by pid (also on Ctrl-C or when any process fails). launch.cpp is the
# outline; each step is a file: preparation (scenario, controller options, run folder,
# calibration), command_lines, children (the processes by pid), observer (what it watches over
# DDS), launch_run (start, designate, wait, measure, tear down), summary.
vsr_add_executable(vsr-launch
  SOURCES main.cpp launch.cpp preparation.cpp command_lines.cpp children.cpp observer.cpp
          launch_run.cpp summary.cpp
  LIBS vsrover::transport vsrover::control vsrover::sim vsrover::stereo vsrover::report
       nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog vsr_app_common
       vsrover::simrover)
add_dependencies(vsr-launch vsr-world vsr-drive vsr-pantilt vsr-camera vsr-servo)
