// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The whole loop in one process: a scenario's simulated world and rover, the controller
/// (vsr::control::VisualServo) on the simulated devices, the operator's designation of the
/// scenario's target point, the traverse, and what it measured against ground truth.
///
/// The runner's parts: what it measured (run_summary.h), one row per control cycle
/// (telemetry.h). The controller sees the simulated camera through control::FreshFrameCamera,
/// the stale-frame filter vsr-servo uses; the simulated camera renders at the current instant, so
/// in one process no frame is ever stale and the filter passes every one.
///
/// Outputs (RunOptions::out, `vsr-sim run --out DIR`):
/// - summary.json (RunSummary::toJson()): reached (the goals: arrived, true range under the goal
///   distance, fixated within the goal at 128x120), final true and estimated range, final
///   fixation error against the designated point, distance driven, simulated time, losses (with
///   their causes judged from ground truth), re-acquisitions, every state transition with its
///   reason;
/// - telemetry.csv: one row per control cycle (time, pose, head, tracker, range, commands);
/// - options.yaml (the resolved controller options) and calibration.yaml (the stereo
///   calibration used);
/// - report.md: the run for people (the measures against the goals, losses, transitions, and the
///   figures);
/// - PNG plots after the paper's figures: trajectory.png (Fig. 9, the path over the scene map),
///   correlation.png (Fig. 8, correlation peak per iteration), range.png (Fig. 7, estimated vs
///   true range), image_track.png (Fig. 10, the peak's location in the image during motion),
///   commands.png (speeds and head angles).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/control/servo.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/simrover/run_summary.h"
#include "vsrover/simrover/telemetry.h"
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

  /// Checks every field: times finite and within [0, 1e6] s (settleTime within [0, 1e4] s),
  /// goals finite and > 0, and servo.validate(). runClosedLoop() calls it.
  /// \throws vsr::InvalidArgument naming the field, its value and the range.
  void validate() const;
};

/// The files runClosedLoop() writes into options.out (none when out is empty): the list above,
/// the figures only with options.plots. A program checks them against its inputs
/// (report::refuseInputOverwrite()) before the run.
[[nodiscard]] std::vector<std::filesystem::path> runOutputFiles(const RunOptions& options);

/// Runs \p scenario closed-loop. \p telemetry (optional) receives every row.
/// \throws vsr::Exception for invalid options or scenario files; a failed approach is a summary.
RunSummary runClosedLoop(const sim::Scenario& scenario, const RunOptions& options,
                         std::vector<TelemetryRow>* telemetry = nullptr);

}  // namespace vsr::simrover
