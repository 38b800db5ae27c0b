vsr_add_layer(core SOURCES src/geometry.cpp src/image.cpp)
if(VSR_BUILD_TESTS)
  vsr_add_test(core_test SOURCES test/image_test.cpp LIBS vsrover::core LABELS unit)
endif()
