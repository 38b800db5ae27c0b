# vsr-operator: the operator console. A web page served by cpp-httplib on 127.0.0.1 only; its
# HTML, CSS and plain JavaScript (web/) are compiled in. The console itself (the link to the
# rover over DDS with its uplink and downlink delays in simulated time, the view of the rover,
# the commands, the scripted operator) is vsrover::console; this program serves it, and with
# --launch starts the simulated rover itself (vsr-launch --no-designate).
set(_web ${CMAKE_CURRENT_SOURCE_DIR}/web)
file(GLOB _web_files CONFIGURE_DEPENDS ${_web}/*.html ${_web}/*.js ${_web}/*.css)
set(_assets ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${_assets}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${_web} -DOUTPUT=${_assets}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${_web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the operator console's web page")
find_package(Threads REQUIRED)
# Debian's libcpp-httplib-dev ships httplib.h with the implementation compiled in libcpp-httplib;
# its pkg-config file gives the feature macros the library was built with (they change the
# layout of httplib::Request: they must match).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VSR_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
vsr_add_executable(vsr-operator SOURCES main.cpp ${_assets}
  LIBS vsrover::console vsrover::report CLI11::CLI11 spdlog::spdlog vsr_app_common
       PkgConfig::VSR_HTTPLIB Threads::Threads)
target_include_directories(vsr-operator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(vsr-operator vsr-launch)
