# vsr-drive: the drive base as a DDS device (limits, watchdog, state); backends: kinematic (on its
# own) and world (the base of vsr-world's simulated rover). Real hardware: an adapter
# implementing vsr::robot::DriveBase (libvsrover/devices, docs/topics.md).
vsr_add_executable(vsr-drive SOURCES main.cpp LIBS vsr_app_dds vsrover::devices)
