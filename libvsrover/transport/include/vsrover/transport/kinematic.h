// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Self-contained simulated hardware for a device process run on its own (vsr-drive and
/// vsr-pantilt `--backend kinematic`, tests): ideal kinematics on the wall clock, no world.
/// For one consistent simulated world (images that move with the base and the head) use
/// vsr-world and the `world` backends instead.
///
/// They are also the reference for writing a hardware adapter: an adapter implements
/// robot::DriveBase / robot::PanTilt the same way (calls come from one thread, at most every few
/// milliseconds, and must not block).
#pragma once

#include <chrono>

#include "vsrover/robot/interfaces.h"

namespace vsr::transport {

struct KinematicDriveOptions {
  double maxAccel = 0.2;      ///< Speed change limit (m/s^2, > 0). Default 0.2.
  double maxTurnAccel = 0.5;  ///< Turn rate change limit (rad/s^2, > 0). Default 0.5.
  void validate() const;
};

/// A base whose speed and turn rate follow the command with limited acceleration; state().time
/// is the realtime clock.
class KinematicDriveBase : public robot::DriveBase {
 public:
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

/// A head that moves at its rate limit towards commanded angles, or at commanded rates, and
/// stops at its joint limits; starts at (pan0, tilt0).
class KinematicPanTilt : public robot::PanTilt {
 public:
  explicit KinematicPanTilt(const robot::HeadLimits& limits = {}, double pan0 = 0.0,
                            double tilt0 = 0.0);
  [[nodiscard]] robot::HeadLimits limits() const override { return limits_; }
  void commandAngles(double pan, double tilt) override;
  void commandRates(double panRate, double tiltRate) override;
  [[nodiscard]] robot::HeadState state() const override;

 private:
  void update() const;
  robot::HeadLimits limits_;
  bool rateMode_ = false;
  double targetPan_ = 0.0;
  double targetTilt_ = 0.0;
  double panRateCmd_ = 0.0;
  double tiltRateCmd_ = 0.0;
  mutable double pan_ = 0.0;
  mutable double tilt_ = 0.0;
  mutable double panRate_ = 0.0;
  mutable double tiltRate_ = 0.0;
  mutable std::chrono::steady_clock::time_point last_;
};

}  // namespace vsr::transport
