# vsr-launch: starts vsr-world, vsr-drive, vsr-pantilt, vsr-camera and vsr-servo on loopback for
# a scenario (posix_spawn, one log per process), designates its target, waits for arrival and
# tears the set down by pid (also on Ctrl-C or when any process fails).
vsr_add_executable(vsr-launch SOURCES main.cpp launch.cpp
  LIBS vsrover::transport vsrover::control vsrover::sim vsrover::stereo vsrover::report
       nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog vsr_app_common
       vsrover::simrover)
add_dependencies(vsr-launch vsr-world vsr-drive vsr-pantilt vsr-camera vsr-servo)
