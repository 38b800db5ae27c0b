# report/: the pictures and numbers people look at (PNG plots, figures, heatmaps, overlays, sign
# images), CSV tables, text files and progress on stderr. OpenCV draws and encodes, privately:
# the public headers use vsr types only (vsrover/report/opencv.h is an optional header-only
# bridge for callers that have OpenCV themselves).
vsr_add_layer(report
  SOURCES src/atomic_file.cpp src/canvas.cpp src/clip.cpp src/files.cpp src/png.cpp
          src/palette.cpp src/ticks.cpp
          src/plot_transform.cpp src/plot.cpp src/plot_renderer.cpp src/figure.cpp
          src/sign_image_png.cpp src/heatmap.cpp src/surface_png.cpp src/overlay.cpp
          src/csv_writer.cpp src/progress.cpp
  DEPENDS vsrover::correlate
  PRIVATE_DEPENDS opencv_core opencv_imgproc opencv_imgcodecs)

if(VSR_BUILD_TESTS)
  vsr_add_test(report_test
    SOURCES test/ticks_test.cpp test/plot_test.cpp test/figure_test.cpp test/image_png_test.cpp
            test/heatmap_test.cpp test/overlay_test.cpp test/csv_writer_test.cpp
            test/progress_test.cpp test/files_test.cpp test/test_util.cpp
    LIBS vsrover::report opencv_core opencv_imgcodecs LABELS unit)
endif()
