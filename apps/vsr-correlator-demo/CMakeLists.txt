# vsr-correlator-demo: the correlator on a photograph panned by a known motion (docs/correlator.md
# pictures; scripts/make-doc-images.sh).
vsr_add_executable(vsr-correlator-demo SOURCES main.cpp
  LIBS vsrover::report vsrover::correlate vsrover::imageio vsr_app_common CLI11::CLI11 nlohmann_json::nlohmann_json
       opencv_imgproc)
