// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// YAML mapping of the kinematic devices' options: the `kinematic` section of vsr-drive's and
/// vsr-pantilt's --config (the config layer's conventions: a missing key keeps the value given,
/// unknown keys and bad values are vsr::ConfigError naming the file, line and field).
///
/// \code{.yaml}
///   kinematic: {max_accel: 0.2, max_turn_accel: 0.5}                 # vsr-drive
///   kinematic: {pan_min: -3.14, pan_max: 3.14, tilt_min: -1.05, tilt_max: 1.05,
///               max_rate: 3.49, pan0: 0, tilt0: 0}                   # vsr-pantilt
/// \endcode
#pragma once

#include "vsrover/config/yaml.h"
#include "vsrover/devices/kinematic_drive.h"
#include "vsrover/devices/kinematic_pan_tilt.h"

namespace vsr::devices {

/// Reads max_accel and max_turn_accel from \p node over \p options and validates them.
/// \throws vsr::ConfigError (unknown key, wrong type), vsr::InvalidArgument (out of range).
void readKinematicDriveOptions(const config::Node& node, KinematicDriveOptions& options);

/// Reads pan_min, pan_max, tilt_min, tilt_max, max_rate, pan0 and tilt0 from \p node over
/// \p options. The values are checked when the head is built (KinematicPanTilt's constructor),
/// so a program that reads the section but runs another backend is not stopped by them.
/// \throws vsr::ConfigError (unknown key, wrong type).
void readKinematicPanTiltOptions(const config::Node& node, KinematicPanTiltOptions& options);

}  // namespace vsr::devices
