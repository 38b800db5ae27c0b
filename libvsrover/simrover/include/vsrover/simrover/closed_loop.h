// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The whole loop in one process: a scenario's simulated world and rover, the controller
/// (vsr::control::VisualServo) on the simulated devices, the operator's designation of the
/// scenario's target point, the traverse, and what it measured against ground truth.
///
/// Outputs (writeRunOutputs, `vsr-sim run --out DIR`):
/// - summary.json: reached (the goals: arrived, true range under the goal distance, fixated
///   within the goal at 128x120), final true and estimated range, final fixation error against
///   the designated point, distance driven, simulated time, losses (with their causes judged
///   from ground truth), re-acquisitions, every state transition with its reason;
/// - telemetry.csv: one row per control cycle (time, pose, head, tracker, range, commands);
/// - options.yaml (the resolved controller options) and calibration.yaml (the stereo
///   calibration used);
/// - PNG plots after the paper's figures: trajectory.png (Fig. 9, the path over the scene map),
///   correlation.png (Fig. 8, correlation peak per iteration), range.png (Fig. 7, estimated vs
///   true range), image_track.png (Fig. 10, the peak's location in the image during motion),
///   commands.png (speeds and head angles).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsrover/control/servo.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/stereo/calibrate.h"

namespace vsr::simrover {

/// How to run.
struct RunOptions {
  std::string preset = "default";  ///< Name of the controller options (for reports).
  control::ServoOptions servo;     ///< The controller.
  /// The stereo calibration; std::nullopt: calibrate the scenario's cameras first on a
  /// simulated twelve-target capture set (calibrateSimCameras() in sim_calibration.h).
  std::optional<StereoCalibration> calibration;
  /// Give the controller the chassis attitude sensor. Default true (the default preset uses
  /// it for roll hints and feed-forward; the paper preset ignores it).
  bool attitudeSensor = true;
  /// Give up after this much simulated time (s); 0: the scenario's route.max_time_s.
  double maxTime = 0.0;
  /// Keep fixating this long after arrival before the final measurement (s, >= 0). Default 2.
  double settleTime = 2.0;
  /// Goals: true range under this (m) and fixation within goalFixationPx 128x120 pixels.
  double goalRange = 2.0;
  double goalFixationPx = 3.0;
  /// Progress bar on stderr.
  bool progress = true;
  /// Write outputs here (empty: none). Plots too unless plots is false.
  std::filesystem::path out;
  bool plots = true;
  /// Hide the target feature from this time for this long (s; a fault drill for the loss and
  /// search logic; 0: never).
  double hideTargetAt = 0.0;
  double hideTargetFor = 0.0;
};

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

/// Runs \p scenario closed-loop. \p telemetry (optional) receives every row.
/// \throws vsr::Exception for invalid options or scenario files; a failed approach is a summary.
RunSummary runClosedLoop(const sim::Scenario& scenario, const RunOptions& options,
                         std::vector<TelemetryRow>* telemetry = nullptr);

}  // namespace vsr::simrover
