// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// What a closed-loop run measured against ground truth (runClosedLoop() in closed_loop.h): the
/// goals, final ranges and fixation, distance and time, and every loss of the target with its
/// cause. As JSON (summary.json, batch.json) and as a few lines for people (briefReport(), the
/// Ceres style).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsrover/control/supervisor.h"

namespace vsr::simrover {

/// One loss of the target, with its cause as ground truth tells it.
struct LossEvent {
  double time = 0.0;
  double trueRange = 0.0;
  /// The first that applies: "target hidden (drill)" (RunOptions::hideTargetAt), "false match" (the
  /// tracker had already left the target, by more than 16 px), "out of view", "occluded", "chassis
  /// jolt" (roll changed by > 1 deg or pitch by > 1.5 deg in the 2 s before), or "correlation
  /// decay" (none of those).
  std::string cause;
  double rollChangeDeg = 0.0;   ///< Chassis roll change over the 2 s before the loss.
  double pitchChangeDeg = 0.0;  ///< Chassis pitch change over the 2 s before.
  double trackErrorPx = 0.0;    ///< Tracker position minus true pixel just before the loss.
  bool reacquired = false;
};

/// What a run measured.
struct RunSummary {
  std::string scenario;
  std::string preset;
  bool reached = false;      ///< arrived && withinRange && fixated.
  bool arrived = false;      ///< The supervisor ended in `arrived`.
  bool withinRange = false;  ///< Final true range < goalRange.
  bool fixated = false;      ///< Final fixation error < goalFixationPx at 128x120.
  std::string finalState;
  std::string endReason;          ///< Reason of the last transition, or the time limit.
  double startRange = 0.0;        ///< True range at designation (m).
  double designationRange = 0.0;  ///< Estimated range at designation (m; NaN when none).
  double finalTrueRange = 0.0;    ///< m (midpoint of the optical centres to the point).
  double finalEstimatedRange = 0.0;
  double finalGroundDistance = 0.0;  ///< Body origin to the point, horizontally (m).
  double fixationErrorPx = 0.0;      ///< Designated point vs desired pixel, full resolution.
  double fixationError128 = 0.0;     ///< The same in 128x120 pixels.
  double trackingErrorPx = 0.0;      ///< Tracker position vs the designated point at the end.
  double maxTrackingErrorPx = 0.0;   ///< Largest while tracking (false matches show here).
  double distanceDriven = 0.0;       ///< Odometer (m).
  double simTime = 0.0;              ///< Simulated seconds from designation to the end.
  double driveTime = 0.0;            ///< Seconds spent approaching.
  double meanSpeed = 0.0;            ///< distanceDriven / driveTime (m/s).
  double wallTime = 0.0;             ///< Seconds the run took.
  double maxRollDeg = 0.0;           ///< Largest chassis roll and pitch met (deg).
  double maxPitchDeg = 0.0;
  long cycles = 0;
  int losses = 0;
  int reacquisitions = 0;
  int rangeMeasurements = 0;
  int rangeFailures = 0;
  std::vector<LossEvent> lossEvents;
  std::vector<control::Transition> transitions;

  [[nodiscard]] nlohmann::json toJson() const;
  /// A few lines: reached or not, ranges, fixation, distance, time, losses.
  [[nodiscard]] std::string briefReport() const;
};

}  // namespace vsr::simrover
