// SPDX-License-Identifier: GPL-2.0-or-later
// The Monte Carlo scenario generator of vsr-sim batch: valid, reproducible, within its ranges.
#include <cmath>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/simrover/batch.h"

namespace vsr::simrover {
namespace {

TEST(MonteCarlo, ScenariosAreValidReproducibleAndInRange) {
  const MonteCarloOptions o;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const std::string a = monteCarloScenarioYaml(seed, o);
    EXPECT_EQ(a, monteCarloScenarioYaml(seed, o)) << "seed " << seed;
    const sim::Scenario s = makeMonteCarloScenario(seed, o);
    EXPECT_EQ(s.seed, seed);
    EXPECT_EQ(s.target.feature, "target");
    ASSERT_EQ(s.world.features.size(), static_cast<std::size_t>(1 + o.distractors));
    for (std::size_t k = 1; k < s.world.features.size(); ++k) {
      EXPECT_TRUE(s.world.features[k].distractor);
    }
    // The target's front face o.minDistance .. o.maxDistance from the start.
    const sim::FeatureSpec& t = s.world.features[0];
    const double face = std::hypot(t.x, t.y) - 0.5 * t.depth;
    EXPECT_GE(face, o.minDistance - 0.05) << "seed " << seed;
    EXPECT_LE(face, o.maxDistance + 0.05) << "seed " << seed;
    // The wheel-side rocks roll the mast by atan(h / track) / 2, within the jolt range.
    ASSERT_EQ(s.world.terrain.rocks.size(), static_cast<std::size_t>(o.jolts));
    for (const auto& r : s.world.terrain.rocks) {
      const double roll = std::atan(r.height / 0.8) / 2.0 * 180.0 / 3.14159265358979;
      EXPECT_GE(roll, o.minJoltDeg - 0.01);
      EXPECT_LE(roll, o.maxJoltDeg + 0.01);
    }
    EXPECT_LE(std::abs(s.sim.lighting.gainDriftPerMin), o.maxGainDriftPerMin);
  }
  EXPECT_NE(monteCarloScenarioYaml(1, o), monteCarloScenarioYaml(2, o));
}

TEST(MonteCarlo, OptionsValidate) {
  MonteCarloOptions o;
  o.maxJoltDeg = 12.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = MonteCarloOptions{};
  o.maxDistance = 1.0;
  EXPECT_THROW(monteCarloScenarioYaml(1, o), InvalidArgument);
}

}  // namespace
}  // namespace vsr::simrover
