# libvsrover: one folder per layer, lowest first. A layer may depend only on layers above it in
# this list (see docs/architecture.md).
add_subdirectory(core)
add_subdirectory(signal)
add_subdirectory(correlate)
if(NOT VSR_CORE_ONLY)
  add_subdirectory(imageio)    # the one image-file reader: grey, whole images only, bounded size
  add_subdirectory(config)     # YAML onto Options structs
  add_subdirectory(report)     # PNG plots, figures, heatmaps, overlays, CSV, progress
  add_subdirectory(robot)      # interfaces to the hardware: cameras, pan-tilt, drive, clock
  add_subdirectory(devices)    # adapters implementing robot/: image-file camera, kinematic devices
  add_subdirectory(track)      # vsrSignCorrelationTracker (ViSP tracker plugin)
  add_subdirectory(stereo)     # range correlator, range models (Ceres), roll, calibration files
  add_subdirectory(trackeval)  # trackers against ground truth: sequences, peers, scoring
  add_subdirectory(sim)        # simulated world, rover, mast, stereo cameras, renderer
  add_subdirectory(control)    # gaze fixation, drive law, stop, supervisor, the servo node
  add_subdirectory(transport)  # Cyclone DDS: topics, QoS, device servers and clients, programs
  add_subdirectory(console)    # the operator console: link delays, view of the rover, commands
  add_subdirectory(simrover)   # the simulated rover: devices, calibration, closed loop, batches
endif()

# vsrover::vsrover: every layer built in this configuration.
get_property(_vsr_layers GLOBAL PROPERTY VSR_LAYERS)
add_library(vsrover INTERFACE)
add_library(vsrover::vsrover ALIAS vsrover)
foreach(_layer IN LISTS _vsr_layers)
  target_link_libraries(vsrover INTERFACE vsrover_${_layer})
endforeach()
install(TARGETS vsrover EXPORT vsroverTargets)
