// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// An ideal pan-tilt head for a device process run on its own (vsr-pantilt `--backend
/// kinematic`, tests): it moves at its rate limit towards commanded angles, or at commanded
/// rates, and stops at its joint limits, on the wall clock. Like KinematicDriveBase
/// (kinematic_drive.h) it is the reference for writing a head adapter (robot::PanTilt).
#pragma once

#include <chrono>

#include "vsrover/robot/interfaces.h"

namespace vsr::devices {

/// Where a KinematicPanTilt starts and what it can do. YAML (vsr-pantilt --config, section
/// `kinematic`): pan_min, pan_max, tilt_min, tilt_max, max_rate, pan0, tilt0
/// (vsrover/devices/kinematic_yaml.h).
struct KinematicPanTiltOptions {
  robot::HeadLimits limits;  ///< Joint and rate limits. Default robot::HeadLimits{}.
  double pan0 = 0.0;         ///< Start pan (rad; clamped into the limits). Default 0.
  double tilt0 = 0.0;        ///< Start tilt (rad; clamped into the limits). Default 0.
  /// \throws vsr::InvalidArgument when the limits are empty or max_rate is not positive.
  void validate() const;
};

/// A head that moves at its rate limit towards commanded angles, or at commanded rates, and
/// stops at its joint limits; starts at (pan0, tilt0). state().time is the realtime clock.
class KinematicPanTilt : public robot::PanTilt {
 public:
  /// \throws vsr::InvalidArgument (KinematicPanTiltOptions::validate).
  explicit KinematicPanTilt(const robot::HeadLimits& limits = {}, double pan0 = 0.0,
                            double tilt0 = 0.0);
  explicit KinematicPanTilt(const KinematicPanTiltOptions& options);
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

}  // namespace vsr::devices
