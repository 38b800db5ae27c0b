// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// A scripted operator for delayed runs (vsr-operator --script sequence, the paper's Table 1
/// mode; docs/operator.md): it waits for the first frame to come down, uploads one command
/// sequence (approach the scenario's target where the simulator's truth shows it in that
/// frame, a panorama, a report), waits for the report to come down, and tabulates the
/// traverse as Table 1 does (time, X, Y, heading, distance). No browser: it drives a Console
/// directly, through the same link.
///
/// \code
///   ScriptedOperator op(console, options);
///   if (!op.waitForFirstFrame(abandon)) return 1;
///   if (!op.targetInFrame()) ... error;
///   op.upload();
///   if (!op.waitForReport(abandon)) return 1;
///   const ScriptedRun run = op.result();   // run.toJson(), run.table, run.arrived()
/// \endcode
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vsrover/console/console.h"

namespace vsr::console {

/// The sequence the scripted operator uploads and how it tabulates the run.
struct ScriptedOperatorOptions {
  /// Panorama pan angles (deg, finite, at least one). Default -60, -30, 0, 30, 60.
  std::vector<double> pansDeg{-60, -30, 0, 30, 60};
  double tiltDeg = -10.0;  ///< Panorama tilt (deg, finite). Default -10.
  /// Rover seconds between table rows (>= 0; 0: a row per trajectory point). Default 60.
  double rowEvery = 60.0;
  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// One row of the traverse table (the paper's Table 1 columns).
struct TableRow {
  double minutes = 0.0;     ///< Rover time since the trajectory's first point (min).
  double x = 0.0;           ///< Position (m, simulator truth).
  double y = 0.0;           ///< Position (m).
  double headingDeg = 0.0;  ///< Yaw (deg).
  double distance = 0.0;    ///< Path length driven since the start (m).
};

/// The trajectory \p trajectory ({"t", "x", "y", "yaw"} series, as Console::state gives it)
/// as table rows: the first point, then the first point at least \p rowEvery seconds after the
/// last row, and the last point. Distance is the path length from (\p x0, \p y0).
[[nodiscard]] std::vector<TableRow> traverseTable(const nlohmann::json& trajectory, double x0,
                                                  double y0, double rowEvery);

/// A line of the console's log.
struct LogLine {
  double t = 0.0;      ///< Console time (s).
  std::string source;  ///< "console", "link" or "rover".
  std::string text;    ///< What happened.
};

/// What a scripted run produced.
struct ScriptedRun {
  LinkOptions link;         ///< The link's delays.
  double uploadedAt = 0.0;  ///< Rover time the sequence went on the uplink (s).
  double reportAt = 0.0;    ///< Rover time its report came down (s).
  double wallTime = 0.0;    ///< Wall-clock seconds from the start of the wait to the report.
  /// Odometer from the first frame's truth to the end (m); none without truth at the end.
  std::optional<double> distanceDriven;
  std::optional<std::string> finalState;  ///< The servo's last state; none without a status.
  std::size_t panoramaImages = 0;         ///< Panorama frames that came down.
  std::string report;                     ///< The sequence's report (YAML).
  std::vector<TableRow> table;            ///< traverseTable() of the whole trajectory.
  std::vector<double> xs;                 ///< The trajectory (m): every point that came down.
  std::vector<double> ys;                 ///< Its y coordinates (m).
  std::vector<LogLine> log;               ///< The console's latest log lines.

  /// One command cycle: from the upload to the report coming down (rover s).
  [[nodiscard]] double commandCycle() const { return reportAt - uploadedAt; }
  /// Whether the report says the approach arrived.
  [[nodiscard]] bool arrived() const;
  /// The run as vsr-operator writes it to run.json (null for what is missing).
  [[nodiscard]] nlohmann::json toJson() const;
};

/// See the file comment. Uses the console from the calling thread; another thread polls it.
class ScriptedOperator {
 public:
  /// Starts the wall clock of the run. \throws vsr::InvalidArgument (options).
  ScriptedOperator(Console& console, const LinkOptions& link,
                   const ScriptedOperatorOptions& options);

  /// Waits for a frame taken while the servo was running (it refuses clicks on frames from
  /// before its start: the first status that came down says when that was) and for the
  /// truth. False as soon as \p abandon() says so.
  bool waitForFirstFrame(const std::function<bool()>& abandon);
  /// Whether the truth shows the scenario's target in that frame.
  [[nodiscard]] bool targetInFrame() const;
  /// Uploads the sequence: approach the target's pixel in that frame, the panorama, a report.
  /// \throws vsr::Exception before waitForFirstFrame() returned true.
  CommandReceipt upload();
  /// Waits for the sequence's report to come down. False as soon as \p abandon() says so.
  bool waitForReport(const std::function<bool()>& abandon);
  /// The run. \throws vsr::Exception before waitForReport() returned true.
  [[nodiscard]] ScriptedRun result() const;

 private:
  Console& console_;
  LinkOptions link_;
  ScriptedOperatorOptions options_;
  std::chrono::steady_clock::time_point wall0_;
  nlohmann::json frameState_;  // the console's state when the first frame had come down
  nlohmann::json frameTruth_;  // the truth then
  nlohmann::json finalState_;  // the console's whole state when the report had come down
  double uploadedAt_ = 0.0;
  double reportAt_ = 0.0;
  double wallTime_ = 0.0;
};

}  // namespace vsr::console
