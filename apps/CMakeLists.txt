# Programs. Each lives in its own folder; apps/common holds what several of them share.
add_subdirectory(common)
add_subdirectory(vsr-match)
add_subdirectory(vsr-range)
add_subdirectory(vsr-demo)
add_subdirectory(vsr-track)        # track a designated point through image files
add_subdirectory(vsr-track-eval)   # the tracker against OpenCV and ViSP peers
add_subdirectory(vsr-sim)
if(VSR_BUILD_BENCHMARKS)
  add_subdirectory(vsr-bench)
endif()
