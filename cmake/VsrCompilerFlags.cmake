# Compiler settings for the project's own code.

# ccache, when installed (scripts/setup.sh installs it): an unchanged file compiles once per
# machine. base_dir and hash_dir = false key the cache by paths relative to the source tree, so a
# fresh clone in another folder (a CI run) reuses what an earlier clone compiled; debug info
# names source files relative to the tree for the same reason (run gdb from the tree's root).
option(VSR_CCACHE "Compile through ccache when it is installed" ON)
find_program(VSR_CCACHE_PROGRAM ccache)
find_program(VSR_ENV_PROGRAM env)
if(VSR_CCACHE AND VSR_CCACHE_PROGRAM AND VSR_ENV_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # The sloppiness lets ccache cache files compiled with a precompiled header (its manual:
  # "Precompiled headers"); the project uses no __DATE__ or __TIME__.
  set(_vsr_launcher ${VSR_ENV_PROGRAM} CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true
                    CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
                    ${VSR_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${_vsr_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${_vsr_launcher})
  add_compile_options(-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
  message(STATUS "vsrover: compiling through ${VSR_CCACHE_PROGRAM}")
endif()
# Third-party headers come in through imported targets, whose include directories
# CMake passes as -isystem, so these warnings apply to vsrover code only.

add_library(vsr_warnings INTERFACE)
target_compile_options(vsr_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wnon-virtual-dtor -Wold-style-cast
  -Woverloaded-virtual -Wcast-align -Wformat=2 -Wimplicit-fallthrough -Wmissing-declarations
  -Wundef)
if(VSR_WARNINGS_AS_ERRORS)
  target_compile_options(vsr_warnings INTERFACE -Werror)
endif()
# GCC 12 at -O3 reports -Wrestrict inside libstdc++'s own std::string code (GCC bug 105329,
# fixed in GCC 13); it names no line of ours, so it stays a warning there, not an error.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(vsr_warnings INTERFACE -Wno-error=restrict)
endif()

if(VSR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# x86-64 gets extra kernels (popcnt, AVX2) selected at run time; other targets
# (ARM, the 68060's descendants) build the portable scalar kernels only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(VSR_X86_64 ON)
else()
  set(VSR_X86_64 OFF)
endif()
