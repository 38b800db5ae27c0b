// SPDX-License-Identifier: GPL-2.0-or-later
// Skid-steer kinematics and limits, pan-tilt rate limit, resolution and latency.
#include "vsrover/sim/rover.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"

namespace vsr::sim {
namespace {

TerrainOptions flat() {
  TerrainOptions t;
  t.originX = -30;
  t.originY = -30;
  t.sizeX = 60;
  t.sizeY = 60;
  t.spacing = 0.5;
  return t;
}

TEST(SkidSteer, DrivesStraightAtTheCommandedSpeedAfterTheRamp) {
  const Terrain terrain(flat(), 1);
  DriveOptions o;
  o.latency = 0.0;
  SkidSteerBase base(o, terrain, 0.0, 0.0, 0.0);
  base.command(0.0, 0.07, 0.0);
  base.step(0.0, 10.0);
  // Ramp at maxAccel to 0.07 m/s loses v^2 / (2a) against constant speed.
  const double expected = 0.07 * 10.0 - 0.07 * 0.07 / (2 * o.maxAccel);
  EXPECT_NEAR(base.chassis().x, expected, 1e-3);
  EXPECT_NEAR(base.chassis().y, 0.0, 1e-12);
  EXPECT_NEAR(base.status().v, 0.07, 1e-12);
  EXPECT_NEAR(base.odometer(), expected, 1e-3);
  EXPECT_FALSE(base.status().speedLimited);
}

TEST(SkidSteer, TurnsInPlaceAndFollowsArcs) {
  const Terrain terrain(flat(), 1);
  DriveOptions o;
  o.latency = 0.0;
  o.maxTurnAccel = 1000.0;  // no ramp, so the angles are exact
  o.maxAccel = 1000.0;
  SkidSteerBase base(o, terrain, 0.0, 0.0, 0.0);
  base.command(0.0, 0.0, 0.2);
  base.step(0.0, 2.0);
  EXPECT_NEAR(base.chassis().yaw, 0.4, 1e-9);
  EXPECT_NEAR(base.chassis().x, 0.0, 1e-12);
  // An arc of radius v / w: after a quarter turn the rover is at (R, R) from the start.
  SkidSteerBase arc(o, terrain, 0.0, 0.0, 0.0);
  const double v = 0.06;
  const double w = 0.1;
  arc.command(0.0, v, w);
  const double T = (std::numbers::pi / 2) / w;
  arc.step(0.0, T);
  EXPECT_NEAR(arc.chassis().yaw, std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(arc.chassis().x, v / w, 2e-4);
  EXPECT_NEAR(arc.chassis().y, v / w, 2e-4);
  // Turn slip: the base turns slower than commanded.
  o.turnSlip = 0.25;
  SkidSteerBase slip(o, terrain, 0.0, 0.0, 0.0);
  slip.command(0.0, 0.0, 0.2);
  slip.step(0.0, 2.0);
  EXPECT_NEAR(slip.chassis().yaw, 0.4 * 0.75, 1e-9);
}

TEST(SkidSteer, ClipsToTheLimitsAndSaysSo) {
  const Terrain terrain(flat(), 1);
  DriveOptions o;
  o.latency = 0.0;
  SkidSteerBase base(o, terrain, 0.0, 0.0, 0.0);
  base.command(0.0, 0.5, 0.0);
  base.step(0.0, 5.0);
  EXPECT_TRUE(base.status().speedLimited);
  EXPECT_NEAR(base.status().v, o.maxSpeed, 1e-12);
  EXPECT_NEAR(base.status().commandedV, 0.5, 1e-12);
  // Speed and turn together exceed the wheel limit: both scale down, their ratio kept.
  SkidSteerBase both(o, terrain, 0.0, 0.0, 0.0);
  both.command(0.0, 0.09, 0.25);
  both.step(0.0, 5.0);
  EXPECT_TRUE(both.status().wheelLimited);
  const double wheel = std::abs(both.status().v) + std::abs(both.status().w) * o.track / 2;
  EXPECT_NEAR(wheel, o.maxWheelSpeed, 1e-9);
  EXPECT_NEAR(both.status().w / both.status().v, 0.25 / 0.09, 1e-9);
  // Turn rate limit.
  SkidSteerBase turn(o, terrain, 0.0, 0.0, 0.0);
  turn.command(0.0, 0.0, 2.0);
  turn.step(0.0, 5.0);
  EXPECT_TRUE(turn.status().turnLimited);
  EXPECT_LE(std::abs(turn.status().w), o.maxTurnRate + 1e-12);
  EXPECT_THROW(base.command(0.0, std::nan(""), 0.0), InvalidArgument);
  o.maxSpeed = -1.0;
  EXPECT_THROW(SkidSteerBase(o, terrain, 0.0, 0.0, 0.0), InvalidArgument);
}

TEST(SkidSteer, CommandsTakeEffectAfterTheLatency) {
  const Terrain terrain(flat(), 1);
  DriveOptions o;
  o.latency = 0.5;
  SkidSteerBase base(o, terrain, 0.0, 0.0, 0.0);
  base.command(0.0, 0.07, 0.0);
  base.step(0.0, 0.49);
  EXPECT_EQ(base.status().v, 0.0);
  EXPECT_EQ(base.chassis().x, 0.0);
  base.step(0.49, 0.2);
  EXPECT_GT(base.status().v, 0.0);
}

TEST(PanTilt, RateLimitLatencyAndRange) {
  PanTiltOptions o;
  o.resolutionArcmin = 0.0;
  PanTiltUnit head(o);
  head.command(0.0, PanTiltCommand{PanTiltCommand::Mode::kPosition, 90.0 * kRadPerDeg, 0.0});
  head.step(0.0, o.latency);  // nothing moves during the latency
  EXPECT_EQ(head.pan(), 0.0);
  head.step(o.latency, 0.2);  // 200 deg/s for 0.2 s: 40 deg
  EXPECT_NEAR(head.pan(), 40.0 * kRadPerDeg, 1e-9);
  EXPECT_TRUE(head.status().rateLimited);
  EXPECT_NEAR(head.panRate(), 200.0 * kRadPerDeg, 1e-9);
  head.step(o.latency + 0.2, 1.0);
  EXPECT_NEAR(head.pan(), 90.0 * kRadPerDeg, 1e-12);
  // Beyond the tilt range: stops at the limit and says so.
  head.command(
      2.0, PanTiltCommand{PanTiltCommand::Mode::kPosition, 90.0 * kRadPerDeg, 60.0 * kRadPerDeg});
  head.step(2.0, 2.0);
  EXPECT_NEAR(head.tilt(), o.tiltMaxDeg * kRadPerDeg, 1e-12);
  EXPECT_TRUE(head.status().tiltAtLimit);
  // Rate mode.
  head.command(4.0, PanTiltCommand{PanTiltCommand::Mode::kRate, -10.0 * kRadPerDeg, 0.0});
  head.step(4.0, o.latency + 1.0);
  EXPECT_NEAR(head.pan(), 80.0 * kRadPerDeg, 1e-9);
}

TEST(PanTilt, AnglesMoveInStepsOfTheResolution) {
  PanTiltOptions o;  // 3 arcmin
  PanTiltUnit head(o);
  const double step = 3.0 / 60.0 * kRadPerDeg;
  head.place(10.01 * kRadPerDeg, -5.02 * kRadPerDeg);
  EXPECT_NEAR(std::remainder(head.pan(), step), 0.0, 1e-12);
  EXPECT_NEAR(std::remainder(head.tilt(), step), 0.0, 1e-12);
  EXPECT_LE(std::abs(head.pan() - 10.01 * kRadPerDeg), step / 2 + 1e-12);
  // A command smaller than half a step does not move the head.
  const double before = head.pan();
  head.command(0.0,
               PanTiltCommand{PanTiltCommand::Mode::kPosition, before + 0.4 * step, head.tilt()});
  head.step(0.0, 1.0);
  EXPECT_EQ(head.pan(), before);
}

}  // namespace
}  // namespace vsr::sim
