// SPDX-License-Identifier: GPL-2.0-or-later
// Scenario files: errors name file, line and field; every shipped scenario loads and renders.
#include "vsrover/sim/scenario.h"

#include <filesystem>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/sim/simulator.h"
#include "vsrover_test/errors.h"

namespace vsr::sim {
namespace {

using test::errorOf;

constexpr const char* kMinimalText =
    "name: tiny\n"
    "terrain: {origin: [-5, -5], size: [20, 10], spacing: 0.5}\n"
    "features:\n"
    "  - name: rock\n"
    "    shape: box\n"
    "    position: [6, 0]\n"
    "    size: [1, 2, 0.8]\n"
    "    texture: {procedural: cells, size: 64, scale: 16}\n"
    "target: {feature: rock, point: [0.1, 0.4]}\n";

std::string minimal() {
  return kMinimalText;
}

TEST(Scenario, MinimalFileKeepsTheDefaults) {
  const Scenario s = parseScenario(minimal(), "tiny.yaml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.seed, 1U);
  ASSERT_EQ(s.world.features.size(), 1U);
  EXPECT_EQ(s.world.features[0].shape, FeatureSpec::Shape::kBox);
  EXPECT_DOUBLE_EQ(s.world.features[0].depth, 1.0);
  EXPECT_DOUBLE_EQ(s.world.features[0].width, 2.0);
  EXPECT_DOUBLE_EQ(s.world.features[0].height, 0.8);
  EXPECT_DOUBLE_EQ(s.target.y, 0.1);
  EXPECT_DOUBLE_EQ(s.sim.cameras.baseline, 0.25);
  EXPECT_DOUBLE_EQ(s.sim.cameras.hfovDeg, 28.0);
  EXPECT_DOUBLE_EQ(s.sim.head.mastY, 0.3);
  EXPECT_DOUBLE_EQ(s.sim.head.maxRateDegS, 200.0);
  EXPECT_DOUBLE_EQ(s.sim.head.resolutionArcmin, 3.0);
  EXPECT_DOUBLE_EQ(s.sim.drive.maxSpeed, 0.09);
  EXPECT_DOUBLE_EQ(s.route.stopDistance, 2.0);
  // And the scenario runs.
  Simulator sim(s);
  const StereoFrame f = sim.renderStereo();
  EXPECT_TRUE(f.truth.left.inImage);
  EXPECT_TRUE(*f.truth.left.visible);
}

TEST(Scenario, ErrorsNameFileLineAndField) {
  const std::string missing = errorOf([] { (void)parseScenario("seed: 3\n", "m.yaml"); });
  EXPECT_NE(missing.find("m.yaml"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing field 'name'"), std::string::npos) << missing;

  std::string text = minimal();
  text.replace(text.find("spacing"), 7, "spasing");
  const std::string unknown = errorOf([&] { (void)parseScenario(text, "u.yaml"); });
  EXPECT_NE(unknown.find("u.yaml:2"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown field 'terrain.spasing'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("spacing"), std::string::npos) << unknown;  // the allowed list

  text = minimal();
  text.replace(text.find("[1, 2, 0.8]"), 11, "2");
  const std::string type = errorOf([&] { (void)parseScenario(text, "t.yaml"); });
  EXPECT_NE(type.find("t.yaml:7"), std::string::npos) << type;
  EXPECT_NE(type.find("features[0].size"), std::string::npos) << type;
  EXPECT_NE(type.find("must be a list"), std::string::npos) << type;

  text = minimal() + "cameras: {baseline: fast}\n";
  const std::string number = errorOf([&] { (void)parseScenario(text, "n.yaml"); });
  EXPECT_NE(number.find("n.yaml:10"), std::string::npos) << number;
  EXPECT_NE(number.find("cameras.baseline"), std::string::npos) << number;
  EXPECT_NE(number.find("'fast'"), std::string::npos) << number;

  text = minimal() + "cameras: {baseline: -0.25}\n";
  const std::string range = errorOf([&] { (void)parseScenario(text, "r.yaml"); });
  EXPECT_NE(range.find("r.yaml:10"), std::string::npos) << range;
  EXPECT_NE(range.find("baseline -0.25"), std::string::npos) << range;

  text = minimal();
  text.replace(text.find("{procedural: cells, size: 64, scale: 16}"), 40,
               "{file: no_such_texture.png}");
  const std::string file = errorOf([&] { (void)parseScenario(text, "f.yaml"); });
  EXPECT_NE(file.find("f.yaml:8"), std::string::npos) << file;
  EXPECT_NE(file.find("features[0].texture.file"), std::string::npos) << file;
  EXPECT_NE(file.find("no_such_texture.png"), std::string::npos) << file;
  EXPECT_NE(file.find("searched"), std::string::npos) << file;

  text = minimal();
  text.replace(text.find("feature: rock"), 13, "feature: ledge");
  const std::string target = errorOf([&] { (void)parseScenario(text, "g.yaml"); });
  EXPECT_NE(target.find("g.yaml:9"), std::string::npos) << target;
  EXPECT_NE(target.find("'ledge'"), std::string::npos) << target;

  text = minimal();
  text.replace(text.find("shape: box"), 10, "shape: cube");
  const std::string shape = errorOf([&] { (void)parseScenario(text, "s.yaml"); });
  EXPECT_NE(shape.find("s.yaml:5"), std::string::npos) << shape;
  EXPECT_NE(shape.find("patch, box, dome"), std::string::npos) << shape;

  const std::string io = errorOf([] { (void)loadScenario("/nonexistent/scenario.yaml"); });
  EXPECT_NE(io.find("/nonexistent/scenario.yaml"), std::string::npos) << io;
}

// Every shipped scenario parses, builds its world (real textures from the Debian data
// packages), starts with the target in view and renders a frame that shows it.
TEST(Scenario, ShippedScenariosLoadAndShowTheirTarget) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(VSR_SIM_SCENARIO_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = loadScenario(entry.path());
    EXPECT_FALSE(s.description.empty());
    Simulator sim(s);
    const StereoFrame f = sim.renderStereo();
    EXPECT_TRUE(f.truth.left.inImage);
    EXPECT_TRUE(f.truth.right.inImage);
    EXPECT_TRUE(f.truth.left.visible.value_or(false));
    EXPECT_GT(f.truth.range, s.route.stopDistance);
  }
  EXPECT_GE(count, 7);
}

}  // namespace
}  // namespace vsr::sim
