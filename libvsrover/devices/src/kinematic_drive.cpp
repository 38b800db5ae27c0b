// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/devices/kinematic_drive.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#include "kinematics.h"
#include "realtime.h"

#include "vsrover/core/error.h"

namespace vsr::devices {

using detail::approach;
using detail::elapsed;

void KinematicDriveOptions::validate() const {
  for (const auto& [field, value, unit] :
       {std::tuple{"max_accel", maxAccel, " m/s^2"},
        std::tuple{"max_turn_accel", maxTurnAccel, " rad/s^2"}}) {
    if (!std::isfinite(value) || value < 1e-6 || value > 100.0) {
      char shown[48];
      std::snprintf(shown, sizeof shown, "%.6g", value);
      throw InvalidArgument(std::string("kinematic drive option ") + field + " = " + shown +
                            " is outside 1e-06 .. 100" + unit);
    }
  }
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

void KinematicDriveBase::stop() {
  command(0.0, 0.0);
}

robot::BaseState KinematicDriveBase::state() const {
  update();
  robot::BaseState s;
  s.time = detail::realtimeNow();
  s.v = v_;
  s.w = w_;
  s.stopped = v_ == 0.0 && w_ == 0.0 && targetV_ == 0.0 && targetW_ == 0.0;
  s.odometer = odometer_;
  return s;
}

}  // namespace vsr::devices
