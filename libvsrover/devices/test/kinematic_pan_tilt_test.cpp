// SPDX-License-Identifier: GPL-2.0-or-later
// The ideal pan-tilt head: the start pose, angle moves at the rate limit, rate moves stopped at
// the joint limits, and refused limits.
#include "vsrover/devices/kinematic_pan_tilt.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/wall_clock.h"

namespace vsr::devices {
namespace {

using test::sleepFor;

const robot::HeadLimits kLimits{-1.0, 1.0, -0.5, 0.5, 2.0};

TEST(KinematicPanTilt, StartsAtItsStartPoseClampedIntoTheLimits) {
  KinematicPanTilt head(KinematicPanTiltOptions{kLimits, 0.3, 2.0});
  const robot::HeadState s = head.state();
  EXPECT_DOUBLE_EQ(s.pan, 0.3);
  EXPECT_DOUBLE_EQ(s.tilt, 0.5);
  EXPECT_DOUBLE_EQ(head.limits().maxRate, 2.0);
}

TEST(KinematicPanTilt, MovesToAnglesAtItsRateLimitAndHolds) {
  KinematicPanTilt head(kLimits);
  head.commandAngles(0.6, -0.2);
  sleepFor(0.1);
  const robot::HeadState moving = head.state();
  EXPECT_GT(moving.pan, 0.0);
  EXPECT_LT(moving.pan, 0.6);  // 2 rad/s needs 0.3 s for 0.6 rad
  sleepFor(0.4);
  const robot::HeadState there = head.state();
  EXPECT_DOUBLE_EQ(there.pan, 0.6);
  EXPECT_DOUBLE_EQ(there.tilt, -0.2);
  head.commandAngles(5.0, 0.0);  // beyond the limit: clamped
  sleepFor(0.4);
  EXPECT_DOUBLE_EQ(head.state().pan, 1.0);
}

TEST(KinematicPanTilt, RatesStopAtTheJointLimits) {
  KinematicPanTilt head(kLimits);
  head.commandRates(10.0, -1.0);  // pan rate clamped to 2 rad/s
  sleepFor(0.1);
  const robot::HeadState s = head.state();
  EXPECT_GT(s.panRate, 0.0);
  EXPECT_LE(s.panRate, 2.0 + 1e-9);
  sleepFor(0.8);
  const robot::HeadState end = head.state();
  EXPECT_DOUBLE_EQ(end.pan, 1.0);
  EXPECT_DOUBLE_EQ(end.tilt, -0.5);
  sleepFor(0.02);
  EXPECT_DOUBLE_EQ(head.state().panRate, 0.0);
}

TEST(KinematicPanTilt, EmptyLimitsOrNoRateAreRefused) {
  EXPECT_THROW(KinematicPanTilt(robot::HeadLimits{1.0, -1.0, -0.5, 0.5, 2.0}), InvalidArgument);
  EXPECT_THROW(KinematicPanTilt(robot::HeadLimits{-1.0, 1.0, 0.5, -0.5, 2.0}), InvalidArgument);
  KinematicPanTiltOptions o{kLimits, 0.0, 0.0};
  o.limits.maxRate = 0.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

}  // namespace
}  // namespace vsr::devices
