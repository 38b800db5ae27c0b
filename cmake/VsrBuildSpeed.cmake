# Precompiled headers shared by many targets of one kind.
#
# A clean build compiles the same heavy third-party headers again in every file: CLI11 (header
# only) and spdlog/fmt in each program's main.cpp, GoogleTest and GoogleMock in each test file.
# Each costs seconds per file; precompiled once and reused, they cost it once per build tree.
# Two hosts hold the precompiled headers, and the targets of their kind reuse them
# (target_precompile_headers REUSE_FROM), so a one-file program pays nothing extra:
#   vsr_pch_programs  (vsr_add_executable; defined in apps/ after apps/common)
#   vsr_pch_tests     (vsr_add_test; defined in VsrTesting.cmake)
# Only headers whose content does not depend on the project's own macros go in. A header that
# cannot be used (other compiler flags than the host's) is an error (-Winvalid-pch), not a slow
# build that nobody notices. ccache caches files compiled with a precompiled header given its
# sloppiness settings (VsrCompilerFlags.cmake). -DVSR_PCH=OFF compiles without them.
option(VSR_PCH "Precompile the third-party headers that programs and tests share" ON)

# vsr_add_pch_host(<name> HEADERS <header>... LIBS <target>...): an object library that only
# builds the precompiled header; LIBS give it the include paths and definitions of the targets
# that reuse it.
function(vsr_add_pch_host name)
  cmake_parse_arguments(ARG "" "" "HEADERS;LIBS" ${ARGN})
  if(NOT VSR_PCH)
    return()
  endif()
  add_library(${name} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_host.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} vsr_warnings)
  target_compile_features(${name} PRIVATE cxx_std_20)  # what every layer requires of its users
  target_precompile_headers(${name} PRIVATE ${ARG_HEADERS})
endfunction()

# vsr_reuse_pch(<target> <host>): <target> compiles with <host>'s precompiled header, when there
# is one.
function(vsr_reuse_pch target host)
  if(VSR_PCH AND TARGET ${host})
    target_precompile_headers(${target} REUSE_FROM ${host})
    target_compile_options(${target} PRIVATE -Winvalid-pch)
    # With libstdc++ precompiled, GCC 12 at -O2 reports -Warray-bounds, -Wstringop-overflow and
    # -Wstringop-overread inside char_traits.h for `std::string(...) + "literal"` in test files:
    # GCC 12's known false positives in std::string (gone in GCC 13), naming no line of ours. The
    # ASan build checks these bounds at run time.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
                                               -Wno-stringop-overread)
    endif()
  endif()
endfunction()

# Unity builds: each target's sources compile as batches of up to eight files included into one
# generated file. The third-party templates a target's files share (Eigen, OpenCV, ViSP, fmt,
# nlohmann_json, GoogleTest) are then instantiated and optimised once per batch instead of once
# per file: a clean build of the eight files of vsr-launch takes 40 s of CPU as one batch and
# about 100 s as eight files. A file with its own compile options (the AVX2 and AVX-512 kernels)
# is never batched (CMake's rule). The price is in edit-compile cycles: a change recompiles its
# whole batch, so a developer working on one layer may configure with -DVSR_UNITY_BUILD=OFF.
# Files in one batch share a translation unit, so two files of a target must not define the
# same name in an anonymous namespace, and a class may not hold a type from an anonymous
# namespace (GCC's -Wsubobject-linkage treats an included file as a header).
option(VSR_UNITY_BUILD "Compile each target's sources in batches of eight (faster clean builds)" ON)
if(VSR_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
