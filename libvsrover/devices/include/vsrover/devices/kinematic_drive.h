// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// An ideal skid-steer base for a device process run on its own (vsr-drive `--backend
/// kinematic`, tests): speed and turn rate follow the command with limited acceleration on the
/// wall clock, with no world around it. For one consistent simulated world (images that move
/// with the base) use vsr-world and the `world` backends instead.
///
/// It is also the reference for writing a drive adapter: an adapter implements
/// robot::DriveBase the same way (calls come from one thread, at most every few milliseconds,
/// and must not block).
#pragma once

#include <chrono>

#include "vsrover/robot/interfaces.h"

namespace vsr::devices {

/// KinematicDriveBase options. YAML (vsr-drive --config, section `kinematic`): max_accel,
/// max_turn_accel (vsrover/devices/kinematic_yaml.h).
struct KinematicDriveOptions {
  double maxAccel = 0.2;      ///< Speed change limit (m/s^2, 1e-6 .. 100). Default 0.2.
  double maxTurnAccel = 0.5;  ///< Turn rate change limit (rad/s^2, 1e-6 .. 100). Default 0.5.
  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// A base whose speed and turn rate follow the command with limited acceleration; state().time
/// is the realtime clock.
class KinematicDriveBase : public robot::DriveBase {
 public:
  /// \throws vsr::InvalidArgument for bad options.
  explicit KinematicDriveBase(const KinematicDriveOptions& options = {});
  void command(double v, double w) override;
  void stop() override;
  [[nodiscard]] robot::BaseState state() const override;

 private:
  void update() const;
  KinematicDriveOptions options_;
  double targetV_ = 0.0;
  double targetW_ = 0.0;
  mutable double v_ = 0.0;
  mutable double w_ = 0.0;
  mutable double odometer_ = 0.0;
  mutable std::chrono::steady_clock::time_point last_;
};

}  // namespace vsr::devices
