# vsr_app_common: what the programs share (not installed; a static library).
add_library(vsr_app_common STATIC src/cli.cpp src/correlator_flags.cpp)
target_include_directories(vsr_app_common PUBLIC include)
# CLI11 and spdlog are public so that every program compiles with the same definitions as the
# programs' precompiled header (apps/CMakeLists.txt).
target_link_libraries(vsr_app_common PUBLIC vsrover::core CLI11::CLI11 spdlog::spdlog
                                     PRIVATE vsr_warnings)

# vsr_app_dds: the command-line options of the DDS programs (vsr-drive, vsr-pantilt,
# vsr-camera, vsr-world, vsr-servo, vsr-dds) onto vsrover/transport/device_program.h; the
# programs log through spdlog as the library's start-up set it up.
add_library(vsr_app_dds STATIC src/dds_options.cpp)
target_link_libraries(vsr_app_dds PUBLIC vsr_app_common vsrover::transport CLI11::CLI11
                                         spdlog::spdlog
                                  PRIVATE vsr_warnings)
