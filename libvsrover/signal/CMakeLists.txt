# signal/: camera image -> subsampled image -> DoG -> packed sign image. No ViSP or OpenCV here;
# the header-only adapters (adapt_visp.h, adapt_opencv.h) are for callers that have them.
# Hot loops rely on GCC's loop vectoriser, which -O2 (GCC 12) applies only to trivial loops.
set_source_files_properties(src/subsample.cpp src/box_dog.cpp src/sign_front_end.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CONFIG:Release,RelWithDebInfo>:-O3>")
vsr_add_layer(signal
  SOURCES src/subsample.cpp src/box_dog.cpp src/dog.cpp src/sign_image.cpp src/sign_front_end.cpp
  DEPENDS vsrover::core)

if(VSR_BUILD_TESTS)
  vsr_add_test(signal_test
    SOURCES test/subsample_test.cpp test/dog_test.cpp test/sign_front_end_test.cpp
    LIBS vsrover::signal LABELS unit)
  if(NOT VSR_CORE_ONLY)
    vsr_add_test(signal_image_test SOURCES test/real_image_test.cpp test/adapters_test.cpp
      LIBS vsrover::signal vsr_ext_visp opencv_core opencv_imgproc LABELS unit)
  endif()
endif()
