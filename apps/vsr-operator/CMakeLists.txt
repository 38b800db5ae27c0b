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

# The HTTP API onto the console (http_api.h: routes, body limit, error answers): a static
# library of this program's, so that its test serves it as vsr-operator does (not installed).
add_library(vsr_operator_http STATIC http_api.cpp)
target_include_directories(vsr_operator_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsr_operator_http PUBLIC vsrover::console PkgConfig::VSR_HTTPLIB
                                        PRIVATE spdlog::spdlog vsr_warnings)

vsr_add_executable(vsr-operator SOURCES main.cpp ${_assets}
  LIBS vsr_operator_http vsrover::console vsrover::report CLI11::CLI11 spdlog::spdlog
       vsr_app_common Threads::Threads)
target_include_directories(vsr-operator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(vsr-operator vsr-launch)

if(VSR_BUILD_TESTS)
  # The API served on 127.0.0.1 by the test itself and asked with cpp-httplib's client: body
  # limits, malformed queries and bodies, refusals, notices.
  vsr_add_test(vsr_operator_http_test SOURCES test/http_api_test.cpp
    LIBS vsr_operator_http Threads::Threads LABELS unit TIMEOUT 120)
  # The DDS test domain and namespace of the transport layer's tests.
  target_include_directories(vsr_operator_http_test
    PRIVATE ${PROJECT_SOURCE_DIR}/libvsrover/transport/test)
endif()
