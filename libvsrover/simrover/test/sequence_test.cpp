// SPDX-License-Identifier: GPL-2.0-or-later
// An on-board command sequence (approach, panorama, report) executed by the servo node on the
// simulated rover in this process, as vsr-servo runs it: one upload, no operator afterwards.
#include "vsrover/control/sequence.h"

#include <cmath>
#include <numbers>

#include <yaml-cpp/yaml.h>

#include <gtest/gtest.h>

#include "counting_devices.h"
#include "scenario_calibration.h"

#include "vsrover/config/yaml.h"
#include "vsrover/control/servo_node.h"
#include "vsrover/core/error.h"
#include "vsrover/core/units.h"

namespace vsr::simtest {
namespace {

class SequenceTest : public ::testing::Test {
 protected:
  SequenceTest()
      : scenario_(sim::loadScenario(scenarioFile("operator_short.yaml"))),
        rover_(scenario_),
        options_(control::ServoOptions::preset("default")),
        node_(rover_.devices(), calibrationFor(scenario_), options_),
        exec_(node_, rover_.devices()) {}

  // One control period: step the world, the controller's cycle, the sequence.
  void cycle() {
    rover_.robot.step(options_.period);
    const control::CycleRecord& r = node_.cycle();
    exec_.afterCycle(r);
    for (control::PanoramaFrame& f : exec_.takeFrames()) {
      frames_.push_back(std::move(f));
      pansAtShot_.push_back(rover_.sim.truth().pan / kRadPerDeg);
    }
  }
  control::Sequence sequence(std::uint32_t id, double u, double v, const char* pans) {
    const std::string text =
        "id: " + std::to_string(id) + "\nsteps:\n  - approach: {u: " + std::to_string(u) +
        ", v: " + std::to_string(v) + ", time: " + std::to_string(rover_.sim.time()) +
        "}\n  - panorama: {pan_deg: " + pans + ", tilt_deg: -8}\n  - report: {}\n";
    return control::parseSequence(config::parse(text, "test"));
  }

  sim::Scenario scenario_;
  CountedSimRover rover_;
  control::ServoOptions options_;
  control::ServoNode node_;
  control::SequenceExecutor exec_;
  std::vector<control::PanoramaFrame> frames_;
  std::vector<double> pansAtShot_;
};

TEST_F(SequenceTest, ApproachThenPanoramaThenReportWithoutTheOperator) {
  // Before the node has a frame a sequence is refused (a latched one from before a restart).
  EXPECT_THROW(exec_.start(sequence(1, 320, 240, "[0]")), InvalidArgument);
  cycle();
  const sim::Truth t = rover_.sim.truth();
  const control::Sequence s = sequence(2, t.left.pixel.x, t.left.pixel.y, "[-40, 0, 40]");
  std::optional<robot::Designation> d = exec_.start(s);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->id, 2U);
  EXPECT_TRUE(exec_.busy());
  EXPECT_THROW(exec_.start(sequence(3, 1, 1, "[0]")), InvalidArgument);  // one at a time
  const control::DesignationOutcome o = node_.handle(*d);  // as vsr-servo hands it over
  ASSERT_TRUE(o.accepted) << o.message;

  bool sawArrived = false;
  std::optional<std::string> report;
  for (int i = 0; i < 4000 && !report; ++i) {
    cycle();
    sawArrived = sawArrived || node_.status().state == "arrived";
    report = exec_.takeReport();
  }
  ASSERT_TRUE(report) << "no report after 400 s; sequence " << exec_.describe() << ", node "
                      << node_.status().state << ": " << node_.message();
  EXPECT_TRUE(sawArrived);
  EXPECT_FALSE(exec_.busy());
  const YAML::Node y = YAML::Load(*report);
  EXPECT_EQ(y["sequence"].as<int>(), 2);
  EXPECT_EQ(y["outcome"].as<std::string>(), "arrived") << *report;
  EXPECT_EQ(y["images"].as<int>(), 3);
  EXPECT_EQ(y["skipped_pan_deg"].size(), 0U);
  EXPECT_GT(y["final_range_m"].as<double>(), 1.5);
  EXPECT_LT(rover_.sim.truth().range, 2.5);
  // One frame per direction, taken with the head there (the node, released, left it alone).
  ASSERT_EQ(frames_.size(), 3U);
  const double want[] = {-40.0, 0.0, 40.0};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(pansAtShot_[i], want[i], 0.6) << i;
    EXPECT_FALSE(frames_[i].image.empty());
    EXPECT_NE(frames_[i].label.find("image " + std::to_string(i + 1) + "/3"), std::string::npos);
  }
  EXPECT_NE(frames_[0].time, frames_[2].time);
  EXPECT_EQ(node_.status().state, "idle");
  // Released: the node commands nothing; the head stays where the panorama left it.
  const double pan = rover_.sim.truth().pan;
  for (int i = 0; i < 20; ++i) cycle();
  EXPECT_NEAR(rover_.sim.truth().pan, pan, 1e-9);
}

TEST_F(SequenceTest, RefusedApproachStillTakesThePanoramaAndReportsWhy) {
  cycle();
  const control::Sequence s = sequence(5, 900, 100, "[10]");  // outside the 640x480 image
  std::optional<robot::Designation> d = exec_.start(s);
  ASSERT_TRUE(d);
  EXPECT_FALSE(node_.handle(*d).accepted);
  std::optional<std::string> report;
  for (int i = 0; i < 600 && !report; ++i) {
    cycle();
    report = exec_.takeReport();
  }
  ASSERT_TRUE(report);
  const YAML::Node y = YAML::Load(*report);
  EXPECT_EQ(y["outcome"].as<std::string>(), "refused");
  EXPECT_NE(y["reason"].as<std::string>().find("outside the 640x480 image"), std::string::npos)
      << *report;
  EXPECT_EQ(y["images"].as<int>(), 1);
  EXPECT_EQ(rover_.base.moves, 0);
}

}  // namespace
}  // namespace vsr::simtest
