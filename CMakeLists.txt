# vsrover: vision-based control of a planetary rover (visual servoing to a designated feature).
# SPDX-License-Identifier: GPL-2.0-or-later
cmake_minimum_required(VERSION 3.25)
project(vsrover VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Visual servoing of a rover to an operator-designated natural feature")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build libvsrover as shared libraries" ON)
option(VSR_CORE_ONLY "Build only the dependency-free layers (core, signal, correlate), e.g. for an embedded target" OFF)
option(VSR_BUILD_TESTS "Build the gtest suites" ON)
option(VSR_BUILD_BENCHMARKS "Build vsr-bench (Google Benchmark)" ON)
option(VSR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VSR_WARNINGS_AS_ERRORS "Treat warnings in project code as errors" ON)

# Real imagery from Debian packages (docs/references.md, section 4). scripts/setup.sh extracts
# python3-skimage and opencv-doc into VSR_DEBIAN_DATA_DIR; installed packages are found too.
set(VSR_DEBIAN_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.cache/debian-data" CACHE PATH
    "Folder where scripts/setup.sh extracted the data packages (python3-skimage, opencv-doc)")
set(VSR_VISP_IMAGES_DIR "/usr/share/visp-images-data/ViSP-images" CACHE PATH
    "ViSP-images folder of the visp-images-data package")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(VsrWriteIfChanged)
include(VsrCompilerFlags)
include(VsrLayers)
include(VsrBuildSpeed)

if(NOT VSR_CORE_ONLY)
  include(VsrDependencies)
endif()

if(VSR_BUILD_TESTS)
  enable_testing()
  include(VsrTesting)
endif()

if(VSR_BUILD_TESTS AND NOT VSR_CORE_ONLY)
  add_subdirectory(tests/support)
endif()
add_subdirectory(libvsrover)
if(NOT VSR_CORE_ONLY)
  add_subdirectory(apps)
  add_subdirectory(calib)
endif()
if(VSR_BUILD_TESTS AND NOT VSR_CORE_ONLY)
  add_subdirectory(tests)
endif()
if(VSR_CORE_ONLY)
  add_subdirectory(tests/core_smoke)
endif()

include(VsrPackage)
