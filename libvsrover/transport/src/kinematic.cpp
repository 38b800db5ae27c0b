// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/transport/kinematic.h"

#include <algorithm>
#include <cmath>

#include "check.h"
#include "vsrover/transport/messages.h"

namespace vsr::transport {
namespace {

double approach(double current, double target, double maxStep) {
  if (target > current) return std::min(target, current + maxStep);
  return std::max(target, current - maxStep);
}

double elapsed(std::chrono::steady_clock::time_point& last) {
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - last).count();
  last = now;
  return std::clamp(dt, 0.0, 1.0);
}

}  // namespace

void KinematicDriveOptions::validate() const {
  detail::checkRange("kinematic drive", "max_accel", maxAccel, 1e-6, 100.0, " m/s^2");
  detail::checkRange("kinematic drive", "max_turn_accel", maxTurnAccel, 1e-6, 100.0, " rad/s^2");
}

KinematicDriveBase::KinematicDriveBase(const KinematicDriveOptions& options)
    : options_((options.validate(), options)), last_(std::chrono::steady_clock::now()) {}

void KinematicDriveBase::update() const {
  const double dt = elapsed(last_);
  const double v0 = v_;
  v_ = approach(v_, targetV_, options_.maxAccel * dt);
  w_ = approach(w_, targetW_, options_.maxTurnAccel * dt);
  odometer_ += std::abs(0.5 * (v0 + v_)) * dt;
}

void KinematicDriveBase::command(double v, double w) {
  update();
  targetV_ = v;
  targetW_ = w;
}

void KinematicDriveBase::stop() { command(0.0, 0.0); }

robot::BaseState KinematicDriveBase::state() const {
  update();
  robot::BaseState s;
  s.time = realtimeNow();
  s.v = v_;
  s.w = w_;
  s.stopped = v_ == 0.0 && w_ == 0.0 && targetV_ == 0.0 && targetW_ == 0.0;
  s.odometer = odometer_;
  return s;
}

KinematicPanTilt::KinematicPanTilt(const robot::HeadLimits& limits, double pan0, double tilt0)
    : limits_(limits),
      targetPan_(std::clamp(pan0, limits.panMin, limits.panMax)),
      targetTilt_(std::clamp(tilt0, limits.tiltMin, limits.tiltMax)),
      pan_(targetPan_),
      tilt_(targetTilt_),
      last_(std::chrono::steady_clock::now()) {
  if (!(limits.panMin <= limits.panMax) || !(limits.tiltMin <= limits.tiltMax) ||
      !(limits.maxRate > 0.0)) {
    throw InvalidArgument("kinematic head limits are empty or max_rate is not positive");
  }
}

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
  s.time = realtimeNow();
  s.pan = pan_;
  s.tilt = tilt_;
  s.panRate = panRate_;
  s.tiltRate = tiltRate_;
  return s;
}

}  // namespace vsr::transport
