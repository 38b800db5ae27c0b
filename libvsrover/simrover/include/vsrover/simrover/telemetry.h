// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// One row per control cycle of a closed-loop run (runClosedLoop() in closed_loop.h fills them,
/// telemetry.csv holds them, the run's figures plot them): the controller's record beside the
/// simulator's ground truth of the same frame.
#pragma once

#include <string>

namespace vsr::simrover {

/// One telemetry row (telemetry.csv).
struct TelemetryRow {
  double time = 0.0;
  long cycle = 0;
  std::string state;
  double x = 0.0, y = 0.0, z = 0.0, yawDeg = 0.0, pitchDeg = 0.0, rollDeg = 0.0;
  double panDeg = 0.0, tiltDeg = 0.0;
  std::string trackState;
  std::string trackLevel;  ///< coarse, foveal or none.
  double score = 0.0;
  bool refreshed = false;  ///< The template was refreshed (anchored or not).
  bool anchored = false;
  bool bankSearched = false;
  bool wholeImageSearched = false;
  double scale = 1.0;  ///< Tracker's scale and roll (deg) estimates.
  double trackRollDeg = 0.0;
  double rollHintDeg = 0.0;  ///< Hints given to the tracker.
  double hintU = 0.0, hintV = 0.0;
  double trackU = 0.0, trackV = 0.0;  ///< Tracker position (px).
  double trueU = 0.0, trueV = 0.0;    ///< True pixel of the designated point (px).
  bool visible = false;
  double trackErrorPx = 0.0;
  double fixationErrorPx = 0.0;  ///< True pixel minus desired pixel, length.
  bool rangeMeasured = false;
  std::string rangeStatus;      ///< Why a measurement failed ("" when valid or none).
  double rangeMeasuredM = 0.0;  ///< NaN when none this cycle.
  double rangeUsed = 0.0;       ///< NaN when unknown.
  double rangeSigma = 0.0;
  double tiltRange = 0.0;
  double trueRange = 0.0;
  double vCmd = 0.0, wCmd = 0.0, panRateCmd = 0.0, tiltRateCmd = 0.0;
  double v = 0.0, w = 0.0;  ///< Executed by the base.
  double odometer = 0.0;
  std::string limited;
};

}  // namespace vsr::simrover
