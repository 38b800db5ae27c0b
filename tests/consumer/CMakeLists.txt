# A downstream project that uses an installed vsrover through find_package (built by the
# consumer test in tests/CMakeLists.txt, never part of the main build).
cmake_minimum_required(VERSION 3.25)
project(vsrover_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(vsrover 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vsrover::correlate)
