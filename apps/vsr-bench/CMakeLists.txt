find_package(benchmark REQUIRED)
vsr_add_executable(vsr-bench
  SOURCES main.cpp bench_correlator.cpp bench_stereo.cpp
  LIBS vsrover::correlate vsrover::stereo opencv_calib3d benchmark::benchmark nlohmann_json::nlohmann_json opencv_core
       opencv_imgproc)
