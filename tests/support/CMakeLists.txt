# vsr_test_support: finding the Debian-packaged test imagery and making semi-real test data
# (real textures warped by known motions). Used by unit tests and suites; not installed.
add_library(vsr_test_support STATIC src/data.cpp src/warp.cpp src/process.cpp)
target_include_directories(vsr_test_support PUBLIC include)
target_link_libraries(vsr_test_support PUBLIC vsrover::core opencv_core opencv_imgproc
                                              opencv_imgcodecs GTest::gtest
                                       PRIVATE vsrover::imageio vsr_warnings)
