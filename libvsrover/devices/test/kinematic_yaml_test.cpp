// SPDX-License-Identifier: GPL-2.0-or-later
// The `kinematic` sections of vsr-drive's and vsr-pantilt's configuration.
#include "vsrover/devices/kinematic_yaml.h"

#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::devices {
namespace {

TEST(KinematicYaml, DriveReadsThePresentFieldsAndValidates) {
  KinematicDriveOptions o;
  readKinematicDriveOptions(config::parse("max_accel: 0.4"), o);
  EXPECT_DOUBLE_EQ(o.maxAccel, 0.4);
  EXPECT_DOUBLE_EQ(o.maxTurnAccel, 0.5);  // default kept
  EXPECT_THROW(readKinematicDriveOptions(config::parse("max_accel: -1"), o), InvalidArgument);
  try {
    readKinematicDriveOptions(config::parse("max_acel: 0.4"), o);
    ADD_FAILURE() << "an unknown key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("max_acel"), std::string::npos) << e.what();
  }
}

TEST(KinematicYaml, PanTiltReadsLimitsAndStartPose) {
  KinematicPanTiltOptions o;
  readKinematicPanTiltOptions(
      config::parse("{pan_min: -2, pan_max: 2, tilt_min: -0.4, tilt_max: 0.6, max_rate: 1.5, "
                    "pan0: 0.1, tilt0: -0.1}"),
      o);
  EXPECT_DOUBLE_EQ(o.limits.panMin, -2.0);
  EXPECT_DOUBLE_EQ(o.limits.panMax, 2.0);
  EXPECT_DOUBLE_EQ(o.limits.tiltMin, -0.4);
  EXPECT_DOUBLE_EQ(o.limits.tiltMax, 0.6);
  EXPECT_DOUBLE_EQ(o.limits.maxRate, 1.5);
  EXPECT_DOUBLE_EQ(o.pan0, 0.1);
  EXPECT_DOUBLE_EQ(o.tilt0, -0.1);
  EXPECT_THROW(readKinematicPanTiltOptions(config::parse("pan: 1"), o), ConfigError);
  // Empty limits are read as given and refused when the head is built.
  readKinematicPanTiltOptions(config::parse("{pan_min: 1, pan_max: -1}"), o);
  EXPECT_THROW(KinematicPanTilt{o}, InvalidArgument);
}

}  // namespace
}  // namespace vsr::devices
