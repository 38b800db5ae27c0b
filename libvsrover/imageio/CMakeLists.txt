# imageio/: the one reader of image files (PNG, JPEG, PGM, whatever OpenCV decodes) as 8-bit
# grey, refusing truncated and corrupt images and bounding what a read allocates, and the grey
# PNG writer. cv::Mat appears in its header (readGrayMat), so opencv_core is public.
vsr_add_layer(imageio
  SOURCES src/image_header.cpp src/image_file.cpp
  DEPENDS vsrover::core opencv_core
  PRIVATE_DEPENDS opencv_imgcodecs)

if(VSR_BUILD_TESTS)
  vsr_add_test(imageio_test
    SOURCES test/image_header_test.cpp test/image_file_test.cpp
    LIBS vsrover::imageio opencv_core opencv_imgcodecs LABELS unit)
  target_include_directories(imageio_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
