# vsr-pantilt: the pan-tilt head as a DDS device (joint and rate limits, rate timeout, joint
# states); backends: kinematic and world (vsr-world's head). Real hardware: an adapter
# implementing vsr::robot::PanTilt (libvsrover/devices, docs/topics.md).
vsr_add_executable(vsr-pantilt SOURCES main.cpp LIBS vsr_app_dds vsrover::devices)
