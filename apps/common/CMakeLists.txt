# vsr_app_common: what the programs share (not installed; a static library).
add_library(vsr_app_common STATIC src/cli.cpp)
target_include_directories(vsr_app_common PUBLIC include)
target_link_libraries(vsr_app_common PUBLIC vsrover::core opencv_core opencv_imgcodecs
                                     PRIVATE vsr_warnings)
