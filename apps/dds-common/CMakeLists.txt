# vsr_dds_app: what the DDS programs share (vsr-drive, vsr-pantilt, vsr-camera, vsr-world,
# vsr-dds): the common command-line options, logging, the device loop. Not installed.
add_library(vsr_dds_app STATIC src/device_app.cpp)
target_include_directories(vsr_dds_app PUBLIC include)
target_link_libraries(vsr_dds_app PUBLIC vsrover::transport vsr_app_common CLI11::CLI11
                                         spdlog::spdlog
                                  PRIVATE vsr_warnings)
