// SPDX-License-Identifier: GPL-2.0-or-later
// The robot/ interfaces over the simulator: time, frames, head, base and attitude follow the
// simulator's truth.
#include "vsrover/simrover/sim_devices.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vsrover/sim/scenario.h"
#include "vsrover_test/short_scenario.h"

namespace vsr::simrover {
namespace {

sim::Scenario scenario(const std::string& rocks = "") {
  return sim::parseScenario(test::shortScenarioYaml(5.5, rocks), "short.yaml");
}

TEST(SimDevices, FramesCarryTheSimulatedTimeAndTruth) {
  sim::Simulator s(scenario());
  SimRobot robot(s);
  const robot::Devices d = robot.devices();
  ASSERT_NE(d.attitude, nullptr);
  const robot::CameraModel m = d.camera->model();
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_NEAR(m.px, 320.0 / std::tan(14.0 * 3.14159265358979 / 180.0), 1e-6);
  EXPECT_DOUBLE_EQ(m.baseline, 0.25);
  robot::StereoFrame f;
  ASSERT_TRUE(d.camera->grab(f, 1.0));
  EXPECT_EQ(f.sequence, 0u);
  EXPECT_EQ(f.left.width(), 640);
  EXPECT_EQ(f.right.height(), 480);
  EXPECT_DOUBLE_EQ(f.time, d.clock->now());
  // The head starts on the target: its true pixel is near the image centre.
  EXPECT_NEAR(robot.camera.lastTruth().left.pixel.x, m.u0, 2.0);
  robot.step(0.5);
  ASSERT_TRUE(d.camera->grab(f, 1.0));
  EXPECT_EQ(f.sequence, 1u);
  EXPECT_NEAR(f.time, 0.5, 1e-9);
  robot.camera.dropFrames(2);
  EXPECT_FALSE(d.camera->grab(f, 1.0));
  EXPECT_FALSE(d.camera->grab(f, 1.0));
  EXPECT_TRUE(d.camera->grab(f, 1.0));
  EXPECT_NE(robot.devices().attitude, nullptr);
  SimRobot blind(s, false);
  EXPECT_EQ(blind.devices().attitude, nullptr);
}

TEST(SimDevices, HeadAndBaseFollowCommands) {
  sim::Simulator s(scenario());
  SimRobot robot(s);
  const robot::Devices d = robot.devices();
  const robot::HeadLimits lim = d.head->limits();
  EXPECT_NEAR(lim.maxRate, 200.0 * 3.14159265358979 / 180.0, 1e-9);
  const double pan0 = d.head->state().pan;
  d.head->commandRates(0.1, 0.0);
  robot.step(1.0);
  EXPECT_NEAR(d.head->state().pan - pan0, 0.1 * (1.0 - 0.05), 0.01);  // 50 ms latency
  d.head->commandRates(0.0, 0.0);
  EXPECT_TRUE(d.base->state().stopped);
  d.base->command(0.05, 0.0);
  robot.step(2.0);
  robot::BaseState b = d.base->state();
  EXPECT_FALSE(b.stopped);
  EXPECT_NEAR(b.v, 0.05, 1e-6);
  EXPECT_GT(b.odometer, 0.05);
  d.base->stop();
  robot.step(1.0);
  b = d.base->state();
  EXPECT_TRUE(b.stopped);
  EXPECT_EQ(b.stopReason, "command");
  EXPECT_NEAR(b.v, 0.0, 1e-9);
}

TEST(SimDevices, AttitudeFollowsTheChassisOverARock) {
  // A 10 cm rock under the right wheels 1 m ahead (the body passes over y = -0.4).
  sim::Simulator s(scenario("{x: 1.0, y: -0.4, height: 0.10, radius: 0.3}"));
  SimRobot robot(s);
  const robot::Devices d = robot.devices();
  d.base->command(0.08, 0.0);
  double maxRoll = 0.0;
  double maxRate = 0.0;
  for (int k = 0; k < 300; ++k) {
    robot.step(0.1);
    const robot::Attitude a = *d.attitude->attitude();
    EXPECT_NEAR(a.roll, s.truth().chassis.roll, 1e-12);
    EXPECT_NEAR(a.pitch, s.truth().chassis.pitch, 1e-12);
    maxRoll = std::max(maxRoll, std::abs(a.roll));
    maxRate = std::max(maxRate, std::abs(a.rollRate));
  }
  EXPECT_GT(maxRoll * 180.0 / 3.14159265358979, 1.0);
  EXPECT_GT(maxRate, 0.002);
}

}  // namespace
}  // namespace vsr::simrover
