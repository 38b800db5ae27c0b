// SPDX-License-Identifier: GPL-2.0-or-later
// The ideal drive base: limited acceleration towards the command, stopping, the odometer, and
// its options' ranges.
#include "vsrover/devices/kinematic_drive.h"

#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/wall_clock.h"

namespace vsr::devices {
namespace {

using test::sleepFor;

TEST(KinematicDriveBase, StartsStoppedAndFollowsTheCommandWithLimitedAcceleration) {
  KinematicDriveOptions o;
  o.maxAccel = 0.5;
  o.maxTurnAccel = 1.0;
  KinematicDriveBase base(o);
  EXPECT_TRUE(base.state().stopped);
  base.command(0.1, 0.2);
  EXPECT_FALSE(base.state().stopped);  // commanded, not yet moving
  sleepFor(0.05);
  const robot::BaseState early = base.state();
  EXPECT_GT(early.v, 0.0);
  EXPECT_LT(early.v, 0.1);  // 0.5 m/s^2 needs 0.2 s to reach 0.1 m/s
  sleepFor(0.4);
  const robot::BaseState cruising = base.state();
  EXPECT_DOUBLE_EQ(cruising.v, 0.1);
  EXPECT_DOUBLE_EQ(cruising.w, 0.2);
  EXPECT_GT(cruising.odometer, 0.02);
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(cruising.time, now, 0.5);

  base.stop();
  sleepFor(0.4);
  const robot::BaseState stopped = base.state();
  EXPECT_TRUE(stopped.stopped);
  EXPECT_DOUBLE_EQ(stopped.v, 0.0);
  const double odometer = stopped.odometer;
  sleepFor(0.05);
  EXPECT_DOUBLE_EQ(base.state().odometer, odometer);
}

TEST(KinematicDriveOptions, OutOfRangeNamesTheFieldAndTheRange) {
  KinematicDriveOptions o;
  EXPECT_NO_THROW(o.validate());
  o.maxTurnAccel = 0.0;
  try {
    o.validate();
    ADD_FAILURE() << "max_turn_accel 0 was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(),
                 "kinematic drive option max_turn_accel = 0 is outside 1e-06 .. 100 rad/s^2");
  }
  o = KinematicDriveOptions{};
  o.maxAccel = 1000.0;
  EXPECT_THROW(KinematicDriveBase{o}, InvalidArgument);
}

}  // namespace
}  // namespace vsr::devices
