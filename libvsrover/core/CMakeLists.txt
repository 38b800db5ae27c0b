vsr_add_layer(core SOURCES src/geometry.cpp src/image.cpp src/data_path.cpp src/format.cpp)
# Default data folders compiled in (environment variables override them at run time).
set_source_files_properties(src/data_path.cpp PROPERTIES COMPILE_DEFINITIONS
  "VSR_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\";VSR_DEFAULT_DEBIAN_DATA_DIR=\"${VSR_DEBIAN_DATA_DIR}\";VSR_DEFAULT_VISP_IMAGES_DIR=\"${VSR_VISP_IMAGES_DIR}\"")
if(VSR_BUILD_TESTS)
  vsr_add_test(core_test SOURCES test/image_test.cpp test/data_path_test.cpp test/format_test.cpp
    LIBS vsrover::core LABELS unit)
endif()
