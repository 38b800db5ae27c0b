# Programs. Each lives in its own folder; apps/common holds what several of them share (the
# command-line helpers, and the DDS programs' common options).
add_subdirectory(common)
# Every program parses its command line with CLI11 and most log through spdlog: precompiled once
# (cmake/VsrBuildSpeed.cmake). vsr_app_common gives every program the same definitions.
vsr_add_pch_host(vsr_pch_programs
  HEADERS <CLI/CLI.hpp> <spdlog/spdlog.h> <fmt/format.h> <filesystem> <functional> <memory>
          <string> <vector>
  LIBS vsr_app_common)
add_subdirectory(vsr-match)
add_subdirectory(vsr-range)
add_subdirectory(vsr-demo)         # the main job: the simulated traverse
add_subdirectory(vsr-correlator-demo)  # the correlator on a panned photograph (docs pictures)
add_subdirectory(vsr-track)        # track a designated point through image files
add_subdirectory(vsr-track-eval)   # the tracker against OpenCV and ViSP peers
add_subdirectory(vsr-sim)
add_subdirectory(vsr-drive)       # drive base as a DDS device (limits, watchdog)
add_subdirectory(vsr-pantilt)     # pan-tilt head as a DDS device
add_subdirectory(vsr-camera)      # stereo pair as a DDS device (image files, simulator)
add_subdirectory(vsr-world)       # the simulated world in its own process
add_subdirectory(vsr-servo)       # the vision-based controller as a DDS process
add_subdirectory(vsr-launch)      # starts the set on loopback for a scenario
add_subdirectory(vsr-dds)         # DDS command-line tool
add_subdirectory(vsr-operator)    # the operator console (web page on 127.0.0.1) and the link delay
if(VSR_BUILD_BENCHMARKS)
  add_subdirectory(vsr-bench)
endif()
