// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-launch: the whole rover on loopback for a scenario, as separate processes.
//
// Starts vsr-world (the simulated world), vsr-drive, vsr-pantilt and vsr-camera (its device
// processes, --backend world) and vsr-servo (the controller) with posix_spawn, each with its
// own log file in OUT/logs; calibrates the scenario's cameras first (OUT/calibration.yaml)
// unless given a calibration; designates the scenario's target point where the world's ground
// truth shows it in the left image (the operator's click); waits for arrival, an abort, the
// time limits, a signal (SIGINT/SIGTERM) or any process ending; tears everything down by pid
// (SIGTERM, then SIGKILL), the controller first; and writes OUT/summary.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vsr::launch {

/// How time works across the processes (docs/topics.md).
enum class TimeMode {
  kLockstep,  ///< vsr-world --lockstep: one frame period per controller answer, as fast as the
              ///< processes allow.
  kRealtime,  ///< vsr-world free-running at --time-scale times the wall clock.
};

struct LaunchOptions {
  std::filesystem::path scenario;  ///< Scenario YAML (required).
  std::filesystem::path out;       ///< Output folder: logs/, calibration.yaml, summary.json.
  std::string preset = "default";  ///< Controller preset (vsr-servo --preset).
  std::filesystem::path config;    ///< Controller options YAML (vsr-servo --config), optional.
  std::filesystem::path calib;     ///< Calibration; empty: calibrate the scenario's cameras.
  TimeMode time = TimeMode::kLockstep;
  double timeScale = 1.0;        ///< kRealtime: simulated seconds per wall second (0 .. 100].
  double lockstepTimeout = 0.2;  ///< kLockstep: vsr-world --lockstep-timeout (s).
  /// Give up after this many simulated seconds from the designation (0: the scenario's
  /// route.max_time_s).
  double maxTime = 0.0;
  double timeout = 900.0;    ///< Give up after this many wall-clock seconds (> 0).
  double settleTime = 2.0;   ///< Keep fixating this long after arrival (simulated s, >= 0).
  double goalRange = 2.0;    ///< Reached: arrived and the true range below this (m).
  bool designate = true;     ///< false: start the set and wait for a signal (operator designates).
  bool keepRunning = false;  ///< After the end, keep the set running until a signal.
  /// vsr-servo --max-designation-age (s; < 0: not given, the servo's default). vsr-operator
  /// raises it for delayed operation, where a click is on an image minutes old.
  double maxDesignationAge = -1.0;
  int domain = -1;                ///< --domain for every process (-1: ROS_DOMAIN_ID or 0).
  std::string ns;                 ///< Controller's namespace; the world's is ns + "/sim".
  std::string logLevel = "info";  ///< --log-level of the processes.
  std::filesystem::path binDir;   ///< Where the programs are (empty: next to vsr-launch).
  bool progress = true;           ///< Progress lines on stdout.

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// One child process.
struct ProcessRecord {
  std::string name;
  int pid = -1;
  std::filesystem::path log;  ///< Its stderr (the programs log there).
  std::filesystem::path out;  ///< Its stdout.
  int exitCode = -1;          ///< After teardown (128 + signal when killed by one).
};

struct LaunchSummary {
  std::string scenario;
  std::string preset;
  std::string timeMode;
  bool reached = false;  ///< Arrived and the true range under the goal.
  bool arrived = false;
  std::string finalState;  ///< Servo's last state.
  std::string
      endReason;  ///< Why the launcher stopped (arrival, abort, time limit, failure, signal).
  std::string lastMessage;  ///< Servo's last status message.
  bool failed = false;      ///< A process ended on its own, or could not be started.
  double startTrueRange = 0.0;
  double finalTrueRange = 0.0;
  double finalEstimatedRange = 0.0;
  double finalGroundDistance = 0.0;
  double distanceDriven = 0.0;   ///< Odometer from the designation to the end (m).
  double fixationErrorPx = 0.0;  ///< True target pixel vs the desired pixel at the end.
  double trackingErrorPx = 0.0;  ///< Tracker's pixel vs the true pixel at the end.
  double simTime = 0.0;          ///< Simulated seconds from the designation to the end.
  double wallTime = 0.0;         ///< Wall-clock seconds from the designation to the end.
  double setupTime = 0.0;        ///< Wall-clock seconds of calibration and start-up before it.
  long cycles = 0;               ///< Servo cycles (statuses with a new frame stamp) in that time.
  double loopRate = 0.0;         ///< cycles / wallTime (control cycles per wall-clock second).
  double realTimeFactor = 0.0;   ///< simTime / wallTime.
  std::vector<std::string> events;  ///< The servo's status messages as they changed, with times.
  std::vector<ProcessRecord> processes;

  [[nodiscard]] nlohmann::json toJson() const;
  [[nodiscard]] std::string briefReport() const;
};

/// Runs the set (see the file comment). Process failures and time limits are summaries, not
/// exceptions. \throws vsr::Exception for invalid options, a scenario or calibration that
/// cannot be read, or a program that is not found.
LaunchSummary runLaunch(const LaunchOptions& options);

}  // namespace vsr::launch
