# Programs. Each lives in its own folder; apps/common holds what several of them share.
if(VSR_BUILD_BENCHMARKS)
  add_subdirectory(vsr-bench)
endif()
