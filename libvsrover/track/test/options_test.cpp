// SPDX-License-Identifier: GPL-2.0-or-later
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/track/tracker_options.h"
#include "vsrover/track/tracker_yaml.h"
#include "vsrover_test/errors.h"

namespace vsr {
namespace {

using test::errorOf;

TEST(TrackerOptions, DefaultsAndPaperPresetValidate) {
  EXPECT_NO_THROW(TrackerOptions{}.validate());
  EXPECT_NO_THROW(TrackerOptions::paper().validate());
}

TEST(TrackerOptions, PaperPresetIsThe1997Tracker) {
  const TrackerOptions p = TrackerOptions::paper();
  EXPECT_EQ(p.refresh.policy, RefreshPolicy::kEveryN);
  EXPECT_EQ(p.refresh.everyN, 5);
  EXPECT_FALSE(p.refresh.anchored);
  EXPECT_EQ(p.search.radius, 0);  // peak over the whole image
  EXPECT_FALSE(p.search.predict);
  EXPECT_FALSE(p.roll.enabled);
  EXPECT_FALSE(p.scale.enabled);
  EXPECT_FALSE(p.foveal.enabled);
  ASSERT_TRUE(p.frontEnd.subsample.has_value());
  EXPECT_EQ(*p.frontEnd.subsample, (Size{128, 120}));
  EXPECT_EQ(p.frontEnd.dog, (DogOptions{10, 14}));
  EXPECT_EQ(p.templateSize, (Size{32, 32}));

  const TrackerOptions d;
  EXPECT_EQ(d.refresh.policy, RefreshPolicy::kAdaptive);
  EXPECT_TRUE(d.refresh.anchored);
  EXPECT_TRUE(d.roll.enabled);
  EXPECT_TRUE(d.scale.enabled);
  EXPECT_TRUE(d.foveal.enabled);
  EXPECT_GT(d.search.radius, 0);
}

TEST(TrackerOptions, PresetByName) {
  EXPECT_EQ(TrackerOptions::preset("paper").refresh.policy, RefreshPolicy::kEveryN);
  EXPECT_EQ(TrackerOptions::preset("default").refresh.policy, RefreshPolicy::kAdaptive);
  const std::string e = errorOf([] { (void)TrackerOptions::preset("papr"); });
  EXPECT_NE(e.find("'papr'"), std::string::npos) << e;
}

TEST(TrackerOptions, ValidationNamesTheField) {
  TrackerOptions o;
  o.accept.minScore = 0.3;
  std::string e = errorOf([&] { o.validate(); });
  EXPECT_NE(e.find("accept.minScore"), std::string::npos) << e;
  EXPECT_NE(e.find("0.3"), std::string::npos) << e;

  o = TrackerOptions{};
  o.refresh.everyN = 0;
  e = errorOf([&] { o.validate(); });
  EXPECT_NE(e.find("refresh.everyN"), std::string::npos) << e;

  o = TrackerOptions{};
  o.foveal.dog = DogOptions{8, 6};
  e = errorOf([&] { o.validate(); });
  EXPECT_NE(e.find("foveal.dog"), std::string::npos) << e;

  o = TrackerOptions{};
  o.templateSize = Size{2, 32};
  e = errorOf([&] { o.validate(); });
  EXPECT_NE(e.find("templateSize"), std::string::npos) << e;

  o = TrackerOptions{};
  o.loss.lossCount = 0;
  e = errorOf([&] { o.validate(); });
  EXPECT_NE(e.find("loss.lossCount"), std::string::npos) << e;

  o = TrackerOptions{};
  o.accept.weakScore = 0.55;  // below minScore
  e = errorOf([&] { o.validate(); });
  EXPECT_NE(e.find("accept.weakScore"), std::string::npos) << e;
}

// Window sizes have upper bounds: a radius of 100000 would allocate gigabytes, and 2000000000
// would overflow to a negative image size, before anything else went wrong.
TEST(TrackerOptions, WindowRadiiHaveUpperBounds) {
  for (const int r : {65, 100000, 2000000000}) {
    TrackerOptions o;
    o.foveal.radius = r;
    EXPECT_EQ(errorOf([&] { o.validate(); }),
              "tracker option foveal.radius = " + std::to_string(r) + " is outside [1, 64]");
  }
  TrackerOptions o;
  o.search.radius = 5000;
  EXPECT_EQ(errorOf([&] { o.validate(); }),
            "tracker option search.radius = 5000 is outside [0, 4096]");
  o = TrackerOptions{};
  o.search.growPerMiss = -1;
  EXPECT_NE(errorOf([&] { o.validate(); }).find("search.growPerMiss = -1"), std::string::npos);
  o = TrackerOptions{};
  o.foveal.radius = TrackerOptions::Foveal::kMaxRadius;
  o.search.radius = TrackerOptions::Search::kMaxSearchRadius;
  EXPECT_NO_THROW(o.validate());
}

TEST(TrackerOptions, PolicyNamesRoundTrip) {
  for (auto p : {RefreshPolicy::kEveryN, RefreshPolicy::kAdaptive, RefreshPolicy::kNever}) {
    EXPECT_EQ(parseRefreshPolicy(refreshPolicyName(p)), p);
  }
  EXPECT_THROW((void)parseRefreshPolicy("sometimes"), InvalidArgument);
}

TEST(TrackerYaml, PresetThenOverrides) {
  const config::Node n = config::parse(
      "preset: paper\nrefresh: {every_n: 3}\naccept: {min_score: 0.65, weak_score: 0.7,"
      " reacquire_score: 0.7}\nfoveal: {enabled: true, dog: [4, 7]}\n",
      "t.yaml");
  TrackerOptions o;
  config::read(n, o);
  EXPECT_EQ(o.refresh.policy, RefreshPolicy::kEveryN);  // from the preset
  EXPECT_EQ(o.refresh.everyN, 3);                       // overridden
  EXPECT_DOUBLE_EQ(o.accept.minScore, 0.65);
  EXPECT_TRUE(o.foveal.enabled);
  EXPECT_EQ(o.foveal.dog, (DogOptions{4, 7}));
  EXPECT_FALSE(o.roll.enabled);  // still the paper's
}

TEST(TrackerYaml, ErrorsNameFileLineAndField) {
  TrackerOptions o;
  std::string e =
      errorOf([&] { config::read(config::parse("refresh:\n  evry_n: 3\n", "a.yaml"), o); });
  EXPECT_NE(e.find("evry_n"), std::string::npos) << e;
  EXPECT_NE(e.find("a.yaml:2"), std::string::npos) << e;

  e = errorOf([&] { config::read(config::parse("accept:\n  min_score: 1.5\n", "b.yaml"), o); });
  EXPECT_NE(e.find("b.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("accept.minScore"), std::string::npos) << e;

  e = errorOf([&] { config::read(config::parse("refresh: {policy: often}\n", "c.yaml"), o); });
  EXPECT_NE(e.find("'often'"), std::string::npos) << e;

  e = errorOf([&] { config::read(config::parse("preset: fast\n", "d.yaml"), o); });
  EXPECT_NE(e.find("'fast'"), std::string::npos) << e;

  e = errorOf([&] { config::read(config::parse("search: {radius: six}\n", "e.yaml"), o); });
  EXPECT_NE(e.find("'six'"), std::string::npos) << e;
}

TEST(TrackerYaml, WriteThenReadGivesTheSameOptions) {
  TrackerOptions o = TrackerOptions::paper();
  o.refresh.everyN = 7;
  o.foveal.templateSize = Size{24, 20};
  o.loss.pattern.rings = 2;
  o.subpixel = SubpixelMethod::kParabola;
  o.frontEnd.subsample = std::nullopt;
  YAML::Emitter out;
  config::write(out, o);
  TrackerOptions back;  // default: every field must come from the text
  config::read(config::parse(out.c_str(), "written"), back);
  EXPECT_EQ(back.refresh.policy, o.refresh.policy);
  EXPECT_EQ(back.refresh.everyN, 7);
  EXPECT_EQ(back.refresh.anchored, o.refresh.anchored);
  EXPECT_EQ(back.foveal.templateSize, (Size{24, 20}));
  EXPECT_EQ(back.foveal.enabled, o.foveal.enabled);
  EXPECT_EQ(back.loss.pattern.rings, 2);
  EXPECT_EQ(back.subpixel, SubpixelMethod::kParabola);
  EXPECT_FALSE(back.frontEnd.subsample.has_value());
  EXPECT_EQ(back.search.radius, o.search.radius);
  EXPECT_EQ(back.roll.enabled, o.roll.enabled);
  EXPECT_DOUBLE_EQ(back.accept.maxRatio, o.accept.maxRatio);
}

}  // namespace
}  // namespace vsr
