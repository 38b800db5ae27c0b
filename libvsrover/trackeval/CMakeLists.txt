# trackeval/: trackers evaluated against ground truth. Sequences rendered from real textures with
# known motion (approach, pan and tilt, roll jolts, lighting), the peer trackers behind one
# interface (this library's tracker, OpenCV matchTemplate NCC, CSRT, KCF, ViSP's
# vpTemplateTracker), and the scoring: success rates, errors, JSON, a table and a figure
# (docs/tracker.md). Used by vsr-track-eval and the tracker's sequence suite.
vsr_add_layer(trackeval
  SOURCES src/sequences.cpp src/peers.cpp src/evaluation.cpp
  DEPENDS vsrover::track vsrover::report opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS vsrover::imageio opencv_imgproc opencv_tracking opencv_video visp_tt)
