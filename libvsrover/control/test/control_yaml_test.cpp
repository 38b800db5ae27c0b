// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/control_yaml.h"

#include <string>

#include <yaml-cpp/yaml.h>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::config {
namespace {

control::ServoOptions parseServo(const std::string& text) {
  control::ServoOptions o;
  read(parse(text, "servo.yaml"), o);
  return o;
}

TEST(ControlYaml, FieldsOverrideThePreset) {
  const control::ServoOptions o = parseServo(
      "preset: paper\n"
      "period: 0.25\n"
      "gaze: {deadband_px: 1.0, offset: [4, -2]}\n"
      "drive:\n"
      "  stop_distance: 1.8\n"
      "  bands: [{min_range: 5, speed: 0.09, max_turn_rate: 0.2}, {min_range: 0, speed: 0.03}]\n"
      "  tilt_cue: {enabled: false}\n"
      "supervisor: {search_timeout: 12}\n"
      "limits: {max_speed: 0.085}\n"
      "head: {mast: [0.1, 0.2, 1.2]}\n"
      "track: {loss: {loss_count: 4}}\n");
  const control::ServoOptions paper = control::ServoOptions::paper();
  EXPECT_DOUBLE_EQ(o.period, 0.25);
  EXPECT_EQ(o.motionHints, paper.motionHints);  // from the preset
  EXPECT_DOUBLE_EQ(o.gaze.deadbandPx, 1.0);
  EXPECT_DOUBLE_EQ(o.gaze.offset.x, 4.0);
  EXPECT_DOUBLE_EQ(o.gaze.offset.y, -2.0);
  EXPECT_DOUBLE_EQ(o.gaze.lambdaNear, paper.gaze.lambdaNear);
  EXPECT_DOUBLE_EQ(o.drive.stopDistance, 1.8);
  ASSERT_EQ(o.drive.bands.size(), 2u);
  EXPECT_DOUBLE_EQ(o.drive.bands[1].speed, 0.03);
  EXPECT_FALSE(o.drive.tiltCue.enabled);
  EXPECT_DOUBLE_EQ(o.drive.rangePeriod, paper.drive.rangePeriod);
  EXPECT_DOUBLE_EQ(o.supervisor.searchTimeout, 12.0);
  EXPECT_DOUBLE_EQ(o.limits.maxSpeed, 0.085);
  EXPECT_DOUBLE_EQ(o.head.mastZ, 1.2);
  EXPECT_EQ(o.track.loss.lossCount, 4);
  EXPECT_EQ(o.track.refresh.policy, paper.track.refresh.policy);
}

TEST(ControlYaml, RoundTrip) {
  for (const char* preset : {"default", "paper"}) {
    control::ServoOptions a = control::ServoOptions::preset(preset);
    a.drive.panOffsetDeg = 7.5;
    a.gaze.offset = Point2d{3.0, 1.0};
    YAML::Emitter out;
    write(out, a);
    ASSERT_TRUE(out.good()) << out.GetLastError();
    const control::ServoOptions b = parseServo(out.c_str());
    EXPECT_DOUBLE_EQ(b.period, a.period);
    EXPECT_EQ(b.motionHints, a.motionHints);
    EXPECT_DOUBLE_EQ(b.drive.panOffsetDeg, 7.5);
    EXPECT_DOUBLE_EQ(b.drive.rangePeriod, a.drive.rangePeriod);
    EXPECT_EQ(b.drive.bands.size(), a.drive.bands.size());
    EXPECT_EQ(b.drive.predictRange, a.drive.predictRange);
    EXPECT_DOUBLE_EQ(b.gaze.lambdaFar, a.gaze.lambdaFar);
    EXPECT_EQ(b.gaze.feedForward, a.gaze.feedForward);
    EXPECT_DOUBLE_EQ(b.gaze.offset.y, 1.0);
    EXPECT_EQ(b.track.refresh.policy, a.track.refresh.policy);
    EXPECT_EQ(b.range.templateSize, a.range.templateSize);
    EXPECT_EQ(b.range.frontEnd.subsample, a.range.frontEnd.subsample);
    EXPECT_DOUBLE_EQ(b.limits.maxHeadAccel, a.limits.maxHeadAccel);
    EXPECT_DOUBLE_EQ(b.head.cameraLeft, a.head.cameraLeft);
    EXPECT_EQ(b.supervisor.maxLosses, a.supervisor.maxLosses);
  }
}

TEST(ControlYaml, ErrorsNameFileLineAndField) {
  try {
    parseServo("drive:\n  stoping_distance: 2\n");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("servo.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("stoping_distance"), std::string::npos) << m;
  }
  try {
    parseServo("gaze:\n  max_rate: -1\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("max_rate"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseServo("preset: fast\n"), ConfigError);
  EXPECT_THROW(parseServo("head: {mast: [1, 2]}\n"), ConfigError);
  EXPECT_THROW(parseServo("period: ten\n"), ConfigError);
}

}  // namespace
}  // namespace vsr::config
