// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/command_limiter.h"

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::control {
namespace {

TEST(CommandLimiter, BoundsAndReports) {
  CommandLimiter lim;
  LimitReport r;
  const Commands c = lim.apply(Commands{0.5, -1.0, 3.0, -0.2}, 0.0, r);
  EXPECT_DOUBLE_EQ(c.v, CommandLimits{}.maxSpeed);
  EXPECT_DOUBLE_EQ(c.w, -CommandLimits{}.maxTurnRate);
  EXPECT_DOUBLE_EQ(c.panRate, CommandLimits{}.maxHeadRate);
  EXPECT_DOUBLE_EQ(c.tiltRate, -0.2);
  EXPECT_TRUE(r.speed);
  EXPECT_TRUE(r.turn);
  EXPECT_TRUE(r.head);
  EXPECT_FALSE(r.accel);
  EXPECT_EQ(r.describe(), "speed,turn,head");
  const Commands d = lim.apply(Commands{0.01, 0.0, 0.0, 0.0}, 0.1, r);
  EXPECT_EQ(r.describe().find("speed"), std::string::npos);
  EXPECT_TRUE(r.accel);  // 0.09 -> 0.01 in 0.1 s exceeds 0.1 m/s^2
  EXPECT_NEAR(d.v, 0.09 - 0.01, 1e-12);
}

TEST(CommandLimiter, SlewLimitsFromRestAfterAStop) {
  CommandLimits l;
  l.maxAccel = 0.2;
  CommandLimiter lim(l);
  LimitReport r;
  (void)lim.apply(Commands{}, 0.0, r);
  Commands c = lim.apply(Commands{0.08, 0.0, 0.0, 0.0}, 0.1, r);
  EXPECT_NEAR(c.v, 0.02, 1e-12);
  EXPECT_TRUE(r.accel);
  c = lim.apply(Commands{0.08, 0.0, 0.0, 0.0}, 0.2, r);
  EXPECT_NEAR(c.v, 0.04, 1e-12);
  lim.baseStopped();
  c = lim.apply(Commands{0.08, 0.0, 0.0, 0.0}, 0.3, r);
  EXPECT_NEAR(c.v, 0.02, 1e-12);
  EXPECT_FALSE(LimitReport{}.any());
}

TEST(CommandLimiter, LimitsValidate) {
  CommandLimits l;
  l.maxHeadRate = -1.0;
  EXPECT_THROW(CommandLimiter{l}, InvalidArgument);
}

}  // namespace
}  // namespace vsr::control
