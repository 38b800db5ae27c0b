# sim/: the simulated world (terrain, rocks, textured features), the rover (skid-steer base,
# articulated chassis, mast and pan-tilt head), the stereo cameras and a renderer of its own.
# Depends on core (DataPath), imageio (texture files), config (scenario YAML), report (PNG,
# maps), ViSP (poses, camera parameters, vpImageIo for the JPEG captures) and Eigen; never on
# track/stereo/control.
# The kernels must give identical pixels: no fused multiply-add contraction anywhere in them
# (GCC contracts by default in C++ once the target has FMA, as -mavx512f does).
set(_sim_kernels src/raster_scalar.cpp)
set_source_files_properties(src/raster_scalar.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
if(VSR_X86_64)
  list(APPEND _sim_kernels src/raster_avx2.cpp src/raster_avx512.cpp src/raster_table_x86.cpp)
  set_source_files_properties(src/raster_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  # -Wno-maybe-uninitialized: GCC 12 warns inside its own <avx512fintrin.h> (GCC bug 105593).
  set_source_files_properties(src/raster_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx2;-ffp-contract=off;-Wno-maybe-uninitialized")
else()
  list(APPEND _sim_kernels src/raster_table_portable.cpp)
endif()

vsr_add_layer(sim
  SOURCES src/texture.cpp src/terrain.cpp src/feature.cpp src/world.cpp
          src/camera.cpp src/renderer.cpp src/rover.cpp src/simulator.cpp src/scenario.cpp
          src/truth_driver.cpp src/capture.cpp src/map.cpp
          ${_sim_kernels}
  DEPENDS vsrover::core vsrover::config vsrover::report vsr_ext_visp Eigen3::Eigen
  PRIVATE_DEPENDS vsrover::imageio visp_io)

if(VSR_BUILD_TESTS)
  vsr_add_test(sim_test
    SOURCES test/geometry_test.cpp test/rover_test.cpp test/render_test.cpp test/simulator_test.cpp
            test/scenario_test.cpp test/capture_test.cpp
    LIBS vsrover::sim vsrover::imageio yaml-cpp LABELS unit)
  target_compile_definitions(sim_test PRIVATE VSR_SIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
endif()
