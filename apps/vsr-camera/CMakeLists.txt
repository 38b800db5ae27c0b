# vsr-camera: the stereo pair as a DDS device; backends: image files (replay a captured sequence)
# and world (vsr-world's simulated cameras). Real cameras: an adapter implementing
# vsr::robot::StereoCamera (libvsrover/devices, docs/topics.md).
vsr_add_executable(vsr-camera SOURCES main.cpp LIBS vsr_app_dds vsrover::devices vsrover::imageio)
