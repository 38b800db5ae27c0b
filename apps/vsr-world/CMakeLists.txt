# vsr-world: the simulated world in its own process. It owns vsr::sim::Simulator and serves the
# rover's drive, head and cameras over DDS in its namespace (default "sim"), as hardware would;
# vsr-drive, vsr-pantilt and vsr-camera with `--backend world` are their device processes.
vsr_add_executable(vsr-world SOURCES main.cpp LIBS vsr_app_dds vsrover::simrover)
