// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/stereo_yaml.h"

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::config {
namespace {

TEST(StereoYaml, ReadsCalibrationOptionsKeepingDefaults) {
  const Node root = parse(
      "correlator:\n  front_end: {subsample: none, dog: [4, 8]}\n  template: [48, 48]\n"
      "  max_disparity: 200\nfit: {loss: cauchy}\nroll: {range_deg: 2}\nmodels: [inverse]\n"
      "preferred: inverse\n",
      "cal.yaml");
  CalibrationOptions o;
  read(root, o);
  EXPECT_FALSE(o.correlator.frontEnd.subsample.has_value());
  EXPECT_EQ(o.correlator.frontEnd.dog, (DogOptions{4, 8}));
  EXPECT_EQ(o.correlator.templateSize, (Size{48, 48}));
  EXPECT_DOUBLE_EQ(o.correlator.maxDisparity, 200.0);
  EXPECT_DOUBLE_EQ(o.correlator.minDisparity, -8.0);  // default kept
  EXPECT_EQ(o.fit.loss, RobustLoss::kCauchy);
  EXPECT_DOUBLE_EQ(o.roll.rangeDeg, 2.0);
  EXPECT_DOUBLE_EQ(o.roll.stepDeg, 0.1);
  ASSERT_EQ(o.models.size(), 1U);
}

TEST(StereoYaml, ErrorsNameFileLineAndField) {
  const auto error = [](const std::string& text) {
    CalibrationOptions o;
    try {
      read(parse(text, "cal.yaml"), o);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(
      error("correlator: {max_disparty: 3}\n").find("unknown field 'correlator.max_disparty'"),
      std::string::npos);
  EXPECT_NE(error("correlator: {max_disparity: -30}\n").find("maxDisparity"), std::string::npos);
  EXPECT_NE(error("fit: {loss: l1}\n").find("unknown robust loss 'l1'"), std::string::npos);
  EXPECT_NE(error("models: [cubic]\n").find("cubic"), std::string::npos);
  EXPECT_NE(error("models: [poly4]\npreferred: inverse\n").find("preferred"), std::string::npos);
  EXPECT_NE(error("roll: {step_deg: 0}\n").find("cal.yaml:1"), std::string::npos);
}

}  // namespace
}  // namespace vsr::config
