// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/devices/kinematic_pan_tilt.h"

#include <algorithm>

#include "kinematics.h"
#include "realtime.h"

#include "vsrover/core/error.h"

namespace vsr::devices {

using detail::approach;
using detail::elapsed;

void KinematicPanTiltOptions::validate() const {
  if (!(limits.panMin <= limits.panMax) || !(limits.tiltMin <= limits.tiltMax) ||
      !(limits.maxRate > 0.0)) {
    throw InvalidArgument("kinematic head limits are empty or max_rate is not positive");
  }
}

KinematicPanTilt::KinematicPanTilt(const robot::HeadLimits& limits, double pan0, double tilt0)
    : KinematicPanTilt(KinematicPanTiltOptions{limits, pan0, tilt0}) {}

KinematicPanTilt::KinematicPanTilt(const KinematicPanTiltOptions& options)
    : limits_((options.validate(), options.limits)),
      targetPan_(std::clamp(options.pan0, limits_.panMin, limits_.panMax)),
      targetTilt_(std::clamp(options.tilt0, limits_.tiltMin, limits_.tiltMax)),
      pan_(targetPan_),
      tilt_(targetTilt_),
      last_(std::chrono::steady_clock::now()) {}

void KinematicPanTilt::update() const {
  const double dt = elapsed(last_);
  const double p0 = pan_;
  const double t0 = tilt_;
  if (rateMode_) {
    pan_ = std::clamp(pan_ + panRateCmd_ * dt, limits_.panMin, limits_.panMax);
    tilt_ = std::clamp(tilt_ + tiltRateCmd_ * dt, limits_.tiltMin, limits_.tiltMax);
  } else {
    pan_ = approach(pan_, targetPan_, limits_.maxRate * dt);
    tilt_ = approach(tilt_, targetTilt_, limits_.maxRate * dt);
  }
  if (dt > 0.0) {
    panRate_ = (pan_ - p0) / dt;
    tiltRate_ = (tilt_ - t0) / dt;
  }
}

void KinematicPanTilt::commandAngles(double pan, double tilt) {
  update();
  rateMode_ = false;
  targetPan_ = std::clamp(pan, limits_.panMin, limits_.panMax);
  targetTilt_ = std::clamp(tilt, limits_.tiltMin, limits_.tiltMax);
}

void KinematicPanTilt::commandRates(double panRate, double tiltRate) {
  update();
  rateMode_ = true;
  panRateCmd_ = std::clamp(panRate, -limits_.maxRate, limits_.maxRate);
  tiltRateCmd_ = std::clamp(tiltRate, -limits_.maxRate, limits_.maxRate);
}

robot::HeadState KinematicPanTilt::state() const {
  update();
  robot::HeadState s;
  s.time = detail::realtimeNow();
  s.pan = pan_;
  s.tilt = tilt_;
  s.panRate = panRate_;
  s.tiltRate = tiltRate_;
  return s;
}

}  // namespace vsr::devices
