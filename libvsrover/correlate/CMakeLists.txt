# correlate/: packed sign templates and the XOR/popcount search. No ViSP or OpenCV here.
set(_kernels src/lanes_scalar.cpp)
# The kernel builds rely on GCC's loop vectoriser, which -O2 (GCC 12) applies only to trivial
# loops: compile them with -O3 in optimised builds.
set(_vsr_kernel_opt "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
set_source_files_properties(src/lanes_scalar.cpp src/correlator.cpp PROPERTIES COMPILE_OPTIONS "${_vsr_kernel_opt}")
if(VSR_X86_64)
  list(APPEND _kernels src/lanes_popcnt.cpp src/lanes_avx2.cpp src/lanes_avx512.cpp
                       src/kernel_table_x86.cpp)
  set_source_files_properties(src/lanes_popcnt.cpp PROPERTIES COMPILE_OPTIONS "-mpopcnt;${_vsr_kernel_opt}")
  set_source_files_properties(src/lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt;${_vsr_kernel_opt}")
  # -Wno-maybe-uninitialized: GCC 12 warns inside its own <avx512fintrin.h> (GCC bug 105593).
  set_source_files_properties(src/lanes_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512vpopcntdq;-mavx2;-mpopcnt;-Wno-maybe-uninitialized;${_vsr_kernel_opt}")
else()
  list(APPEND _kernels src/kernel_table_portable.cpp)
endif()

vsr_add_layer(correlate
  SOURCES src/sign_template.cpp src/texture.cpp src/surface_kernel.cpp src/correlator.cpp
          ${_kernels}
  DEPENDS vsrover::signal)

if(VSR_BUILD_TESTS)
  vsr_add_test(correlate_test
    SOURCES test/kernel_test.cpp test/correlator_test.cpp test/sign_template_test.cpp
    LIBS vsrover::correlate LABELS unit)
  if(NOT VSR_CORE_ONLY)
    vsr_add_test(correlate_accuracy_test SOURCES test/accuracy_test.cpp test/texture_real_test.cpp
      LIBS vsrover::correlate opencv_core opencv_imgproc LABELS unit slow TIMEOUT 600)
    # slow: thousands of correlations for the statistics (100 s under the sanitizers, half of that
    # pass); the sanitizers see the same code in correlate_test.
  endif()
endif()
