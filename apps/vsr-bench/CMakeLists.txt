find_package(benchmark REQUIRED)
vsr_add_executable(vsr-bench
  SOURCES main.cpp bench_correlator.cpp
  LIBS vsrover::correlate benchmark::benchmark nlohmann_json::nlohmann_json opencv_core
       opencv_imgproc)
