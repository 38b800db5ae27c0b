// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/devices/kinematic_yaml.h"

namespace vsr::devices {

void readKinematicDriveOptions(const config::Node& n, KinematicDriveOptions& o) {
  n.allowOnly({"max_accel", "max_turn_accel"});
  n.read("max_accel", o.maxAccel);
  n.read("max_turn_accel", o.maxTurnAccel);
  o.validate();
}

void readKinematicPanTiltOptions(const config::Node& n, KinematicPanTiltOptions& o) {
  n.allowOnly({"pan_min", "pan_max", "tilt_min", "tilt_max", "max_rate", "pan0", "tilt0"});
  n.read("pan_min", o.limits.panMin);
  n.read("pan_max", o.limits.panMax);
  n.read("tilt_min", o.limits.tiltMin);
  n.read("tilt_max", o.limits.tiltMax);
  n.read("max_rate", o.limits.maxRate);
  n.read("pan0", o.pan0);
  n.read("tilt0", o.tilt0);
}

}  // namespace vsr::devices
