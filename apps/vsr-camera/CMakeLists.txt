# vsr-camera: the stereo pair as a DDS device; backends: image files (replay a captured sequence)
# and world (vsr-world's simulated cameras). Real cameras: an adapter implementing
# vsr::robot::StereoCamera (docs/topics.md).
vsr_add_executable(vsr-camera SOURCES main.cpp file_camera.cpp LIBS vsr_dds_app opencv_imgcodecs)
