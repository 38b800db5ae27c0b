# vsr-track-eval: the tracker against OpenCV (NCC, CSRT, KCF) and ViSP (vpTemplateTracker) on
# generated sequences with ground truth (the trackeval layer).
vsr_add_executable(vsr-track-eval SOURCES main.cpp
  LIBS vsrover::trackeval vsr_app_common CLI11::CLI11)
