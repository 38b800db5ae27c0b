# Third-party dependencies, all from Debian 12 packages (scripts/setup.sh installs them).
# VISPConfig.cmake appends -fPIC (and OpenMP flags) to the global CMAKE_CXX_FLAGS; keep the
# project's flags our own.
set(_vsr_saved_cxx_flags "${CMAKE_CXX_FLAGS}")
find_package(VISP 3.5 REQUIRED COMPONENTS core)
set(CMAKE_CXX_FLAGS "${_vsr_saved_cxx_flags}")
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(CycloneDDS 0.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

# ViSP's config exports plain variables; wrap them in one imported target so its headers are
# SYSTEM headers (OpenCV 4.6 headers warn under C++20) and consumers link one name.
if(NOT TARGET vsr_ext_visp)
  add_library(vsr_ext_visp INTERFACE IMPORTED GLOBAL)
  target_include_directories(vsr_ext_visp SYSTEM INTERFACE ${VISP_INCLUDE_DIRS})
  target_link_libraries(vsr_ext_visp INTERFACE ${VISP_LIBRARIES})
endif()
