// SPDX-License-Identifier: GPL-2.0-or-later
// The servo node's rules (designations, parameters, restart) on the simulated rover in this
// process: what vsr-servo does with each message, without DDS in the way.
#include "vsrover/control/servo_node.h"

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "counting_devices.h"
#include "scenario_calibration.h"

#include "vsrover/config/yaml.h"
#include "vsrover/core/error.h"
#include "vsrover/core/numbers.h"

namespace vsr::simtest {
namespace {

using robot::Designation;
using robot::DesignationAction;
class ServoNodeTest : public ::testing::Test {
 protected:
  ServoNodeTest()
      : scenario_(sim::loadScenario(scenarioFile("ledge_8m.yaml"))),
        rover_(scenario_),
        options_(control::ServoOptions::preset("default")) {}

  std::unique_ptr<control::ServoNode> makeNode(const control::ServoNodeOptions& o = {}) {
    return std::make_unique<control::ServoNode>(rover_.devices(), calibrationFor(scenario_),
                                                options_, o);
  }
  // One control period: step the world, then the controller's cycle.
  void cycles(control::ServoNode& node, int n) {
    for (int i = 0; i < n; ++i) {
      rover_.robot.step(options_.period);
      node.cycle();
    }
  }
  Designation click(std::uint32_t id, DesignationAction action = DesignationAction::kApproach) {
    const sim::Truth t = rover_.sim.truth();
    Designation d;
    d.id = id;
    d.action = action;
    d.time = rover_.sim.time();
    d.u = t.left.pixel.x;
    d.v = t.left.pixel.y;
    return d;
  }
  static config::Node yaml(const std::string& text) { return config::parse(text, "test"); }

  sim::Scenario scenario_;
  CountedSimRover rover_;
  control::ServoOptions options_;
};

TEST_F(ServoNodeTest, RefusesDesignationsItCannotServeAndCommandsNothing) {
  auto node = makeNode();
  Designation early = click(1);
  EXPECT_FALSE(node->haveFrame());
  EXPECT_FALSE(node->handle(early).accepted);  // no frame yet
  node->cycle();
  ASSERT_TRUE(node->haveFrame());
  rover_.base.reset();

  // Out of the image, a bad stopping distance, an approach of nothing, a stale stamp.
  Designation d = click(2);
  d.u = 700.0;
  control::DesignationOutcome o = node->handle(d);
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.message.find("outside the 640x480 image"), std::string::npos) << o.message;
  d = click(3);
  d.stoppingDistance = -1.0;
  o = node->handle(d);
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.message.find("stopping distance"), std::string::npos) << o.message;
  d = click(4);
  d.stoppingDistance = kNaN;
  EXPECT_FALSE(node->handle(d).accepted);
  d = click(5);
  d.u = d.v = kNaN;
  o = node->handle(d);
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.message.find("no designation is being served"), std::string::npos) << o.message;
  d = click(6);
  d.time -= 1.0;  // before the node's first frame
  o = node->handle(d);
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.message.find("before this servo's first frame"), std::string::npos) << o.message;
  // Duplicates (id not above the last handled) are ignored, even when they would be valid.
  o = node->handle(click(6));
  EXPECT_TRUE(o.duplicate);
  EXPECT_FALSE(o.accepted);
  // Too old: the node has seen 8 s of frames since the click.
  const Designation old = click(7);
  cycles(*node, 80);
  o = node->handle(old);
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.message.find("before the latest frame"), std::string::npos) << o.message;

  cycles(*node, 5);
  EXPECT_EQ(node->servo().state(), control::SupervisorState::kIdle);
  EXPECT_EQ(node->designationId(), 0U);
  EXPECT_EQ(rover_.base.moves, 0);
  EXPECT_EQ(rover_.base.stops, 0);  // idle: not even a stop
  EXPECT_EQ(node->status().state, "idle");
  EXPECT_EQ(node->status().vCommand, 0.0);
}

TEST_F(ServoNodeTest, FixateHoldsTheBaseApproachDrivesCancelStops) {
  auto node = makeNode();
  node->cycle();
  rover_.base.reset();
  control::DesignationOutcome o = node->handle(click(1, DesignationAction::kFixate));
  ASSERT_TRUE(o.accepted) << o.message;
  EXPECT_EQ(node->designationId(), 1U);
  cycles(*node, 30);
  EXPECT_EQ(node->servo().state(), control::SupervisorState::kFixating);
  EXPECT_EQ(rover_.base.moves, 0);
  EXPECT_GT(rover_.base.stops, 0);
  EXPECT_GT(rover_.head.commands, 0);
  EXPECT_TRUE(node->status().tracking);

  // Parameters do not change while a designation is served.
  EXPECT_THROW(node->setParameters(yaml("drive: {stop_distance: 3.0}")), InvalidArgument);
  EXPECT_EQ(node->options().drive.stopDistance, options_.drive.stopDistance);

  // The operator's drive command for the designated feature.
  Designation go = click(2, DesignationAction::kApproach);
  go.u = go.v = kNaN;
  o = node->handle(go);
  ASSERT_TRUE(o.accepted) << o.message;
  cycles(*node, 40);
  EXPECT_EQ(node->servo().state(), control::SupervisorState::kApproaching);
  EXPECT_GT(rover_.base.moves, 0);
  EXPECT_GT(node->status().vCommand, 0.0);
  EXPECT_GT(node->status().range, 5.0);
  const double odo = rover_.sim.truth().odometer;
  EXPECT_GT(odo, 0.05);

  o = node->handle(click(3, DesignationAction::kCancel));
  ASSERT_TRUE(o.accepted) << o.message;
  EXPECT_EQ(node->servo().state(), control::SupervisorState::kAborted);
  rover_.base.reset();
  cycles(*node, 30);
  EXPECT_EQ(rover_.base.moves, 0);
  EXPECT_EQ(rover_.sim.truth().drive.v, 0.0);  // decelerated to rest within 3 s
  EXPECT_EQ(node->status().vCommand, 0.0);
}

TEST_F(ServoNodeTest, ParametersAreValidatedWhollyAndEchoed) {
  auto node = makeNode();
  node->cycle();
  const std::string before = node->parametersYaml();
  // Unknown key, out of range, wrong type, correlator unlike the calibration: refused, nothing
  // changes.
  for (const char* bad : {"bogus: 1", "period: 100", "drive: 5", "drive: {stop_distance: -2}",
                          "range: {template: [16, 16]}"}) {
    EXPECT_THROW(node->setParameters(yaml(bad)), Exception) << bad;
    EXPECT_EQ(node->parametersYaml(), before) << bad;
  }
  try {
    node->setParameters(yaml("drive: {stop_distanc: 3}"));
    FAIL() << "accepted a misspelt key";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stop_distanc"), std::string::npos) << e.what();
  }
  // A valid set applies and is echoed; auto_approach stays off (the designation decides).
  const std::string now =
      node->setParameters(yaml("drive: {stop_distance: 3.0}\nsupervisor: {auto_approach: true}"));
  EXPECT_EQ(node->options().drive.stopDistance, 3.0);
  EXPECT_FALSE(node->options().supervisor.autoApproach);
  EXPECT_NE(now.find("stop_distance: 3"), std::string::npos) << now;
  EXPECT_EQ(now, node->parametersYaml());
  // The new options serve the next designation.
  node->cycle();
  ASSERT_TRUE(node->handle(click(1)).accepted);
  EXPECT_EQ(node->servo().options().drive.stopDistance, 3.0);
  // A designation's own stopping distance applies to it alone.
  Designation d = click(2);
  d.stoppingDistance = 2.5;
  ASSERT_TRUE(node->handle(d).accepted);
  EXPECT_EQ(node->servo().options().drive.stopDistance, 2.5);
  EXPECT_EQ(node->options().drive.stopDistance, 3.0);
}

TEST_F(ServoNodeTest, RestartedNodeIsIdleAndDoesNotResumeTheOldDesignation) {
  Designation first;
  {
    auto node = makeNode();
    node->cycle();
    first = click(1);
    ASSERT_TRUE(node->handle(first).accepted);
    cycles(*node, 60);
    ASSERT_EQ(node->servo().state(), control::SupervisorState::kApproaching);
    ASSERT_GT(rover_.base.moves, 0);
    // The node dies here without a word (kill -9: no stop is sent).
  }
  rover_.base.reset();
  rover_.head.commands = 0;
  auto node = makeNode();
  node->cycle();
  // The latched designation from before the restart arrives: refused by its stamp.
  control::DesignationOutcome o = node->handle(first);
  EXPECT_FALSE(o.accepted);
  EXPECT_NE(o.message.find("not resumed"), std::string::npos) << o.message;
  cycles(*node, 20);
  EXPECT_EQ(node->servo().state(), control::SupervisorState::kIdle);
  EXPECT_EQ(rover_.base.moves, 0);
  EXPECT_EQ(rover_.base.stops, 0);
  EXPECT_EQ(rover_.head.commands, 0);
  EXPECT_NE(node->status().message.find("refused"), std::string::npos);
  // A fresh designation (the operator clicks again) makes it drive again.
  o = node->handle(click(2));
  ASSERT_TRUE(o.accepted) << o.message;
  cycles(*node, 60);
  EXPECT_GT(rover_.base.moves, 0);
}

}  // namespace
}  // namespace vsr::simtest
