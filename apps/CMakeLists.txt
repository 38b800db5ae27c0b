# Programs. Each lives in its own folder; apps/common holds what several of them share.
add_subdirectory(common)
add_subdirectory(vsr-match)
add_subdirectory(vsr-range)
add_subdirectory(vsr-demo)
if(VSR_BUILD_BENCHMARKS)
  add_subdirectory(vsr-bench)
endif()
