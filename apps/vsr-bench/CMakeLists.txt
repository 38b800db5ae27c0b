find_package(benchmark REQUIRED)
vsr_add_executable(vsr-bench
  SOURCES main.cpp bench_correlator.cpp popcount_bound.cpp bench_stereo.cpp bench_sim.cpp
          bench_tracker.cpp
  LIBS vsrover::correlate vsrover::stereo opencv_calib3d benchmark::benchmark nlohmann_json::nlohmann_json opencv_core
       opencv_imgproc vsrover::sim visp_robot
       vsrover::track opencv_tracking opencv_video vsr_app_common)
if(VSR_X86_64)
  # Its own target flags: the programs' precompiled header (built without them) cannot serve it.
  set_source_files_properties(popcount_bound.cpp PROPERTIES COMPILE_OPTIONS "-mpopcnt"
                                                            SKIP_PRECOMPILE_HEADERS ON)
endif()
# Each bench_*.cpp registers its subcommand from its own anonymous namespace (`registered`,
# `registerAll`): one file, one translation unit, so no unity batches here.
set_target_properties(vsr-bench PROPERTIES UNITY_BUILD OFF)
# vsr-bench dds: latency across processes over loopback.
target_sources(vsr-bench PRIVATE bench_dds.cpp)
target_link_libraries(vsr-bench PRIVATE vsrover::transport opencv_imgcodecs)
# It starts these programs (found next to vsr-bench): latency, and the loop's rate across
# processes against vsr-sim run.
add_dependencies(vsr-bench vsr-drive vsr-camera vsr-launch vsr-world vsr-pantilt vsr-servo vsr-sim)
