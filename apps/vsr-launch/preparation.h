// SPDX-License-Identifier: GPL-2.0-or-later
// Before any process starts: the scenario and the controller's options, the run folder
// (OUT/logs/), the calibration (made from the scenario's cameras unless given) and, in
// lockstep, the devices' configuration.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "launch.h"

#include "vsrover/control/servo.h"
#include "vsrover/sim/scenario.h"

namespace vsr::launch {

/// What the run is: the scenario, the controller's options, its time limit.
struct LaunchPlan {
  sim::Scenario scenario;
  control::ServoOptions servo;  ///< The preset with the options file over it.
  double maxTime = 0.0;         ///< Simulated seconds from the designation to give up.
};

/// Reads the scenario and the controller's options. \throws vsr::Exception for a file that
/// cannot be read or does not validate.
[[nodiscard]] LaunchPlan loadPlan(const LaunchOptions& options);

/// The run folder's files the processes are given.
struct RunFolder {
  std::filesystem::path out;          ///< OUT.
  std::filesystem::path logDir;       ///< OUT/logs: one log per process.
  std::filesystem::path calibration;  ///< The stereo calibration vsr-servo uses.
  /// The device processes' "--config FILE" (lockstep: frequent state), empty otherwise.
  std::vector<std::string> deviceConfig;
};

/// Makes OUT/logs, the calibration (as vsr-sim run makes it for itself: OUT/calibration.yaml)
/// unless the options give one, which is read to fail early, and in lockstep
/// OUT/devices.yaml. \throws vsr::Exception (a calibration that cannot be made or read).
[[nodiscard]] RunFolder prepareRunFolder(const LaunchOptions& options, const LaunchPlan& plan);

}  // namespace vsr::launch
