# A self-check of the dependency-free layers that needs nothing but the C++ runtime: built in
# VSR_CORE_ONLY configurations (e.g. cross-compiled for ARM and run under qemu-user).
add_executable(vsr-core-smoke core_smoke.cpp)
target_link_libraries(vsr-core-smoke PRIVATE vsrover::correlate vsr_warnings)
