// SPDX-License-Identifier: GPL-2.0-or-later
// The on-board command sequences' rules of form: what parseSequence accepts and refuses, and why.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vsrover/config/yaml.h"
#include "vsrover/control/sequence.h"
#include "vsrover/core/error.h"

namespace vsr::control {
namespace {

config::Node yaml(const std::string& text) {
  return config::parse(text, "sequence");
}

TEST(Sequence, ParsesApproachPanoramaReport) {
  const Sequence s = parseSequence(
      yaml("id: 9\nsteps:\n  - approach: {u: 320.5, v: 200, time: 12.25, stopping_distance: 2.5}\n"
           "  - panorama: {pan_deg: [-45, 0, 45], tilt_deg: -12, settle: 0.3}\n  - report: {}\n"));
  EXPECT_EQ(s.id, 9U);
  EXPECT_FALSE(s.release);
  ASSERT_TRUE(s.approach);
  EXPECT_EQ(s.approach->id, 9U);
  EXPECT_EQ(s.approach->action, robot::DesignationAction::kApproach);
  EXPECT_DOUBLE_EQ(s.approach->u, 320.5);
  EXPECT_DOUBLE_EQ(s.approach->v, 200.0);
  EXPECT_DOUBLE_EQ(s.approach->time, 12.25);
  EXPECT_DOUBLE_EQ(s.approach->stoppingDistance, 2.5);
  ASSERT_TRUE(s.panorama);
  EXPECT_EQ(s.panorama->panDeg, (std::vector<double>{-45, 0, 45}));
  EXPECT_DOUBLE_EQ(s.panorama->tiltDeg, -12.0);
  EXPECT_DOUBLE_EQ(s.panorama->settle, 0.3);
  EXPECT_TRUE(s.report);

  const Sequence r = parseSequence(yaml("id: 10\nrelease: true\n"));
  EXPECT_TRUE(r.release);
  EXPECT_FALSE(r.approach);
}

void expectRefused(const std::string& text, const std::string& why) {
  try {
    (void)parseSequence(yaml(text));
    FAIL() << "accepted: " << text;
  } catch (const Exception& e) {
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

TEST(Sequence, RefusesMalformedSequencesNamingTheProblem) {
  expectRefused("steps: [{report: {}}]\n", "needs an id");
  expectRefused("id: 0\nsteps: [{report: {}}]\n", "id must be > 0");
  expectRefused("id: 1\n", "needs steps");
  expectRefused("id: 1\nsteps: []\n", "must not be empty");
  expectRefused("id: 1\nsteps: [{dance: {}}]\n", "unknown step 'dance'");
  expectRefused("id: 1\nsteps: [{approach: {u: 1, v: 2}}]\n", "needs u, v");
  expectRefused("id: 1\nsteps: [{approach: {u: 1, v: 2, time: 0, speed: 3}}]\n", "speed");
  expectRefused("id: 1\nsteps: [{report: {}}, {panorama: {}}]\n", "before report");
  expectRefused("id: 1\nsteps: [{panorama: {pan_deg: []}}]\n", "1 .. 36 angles");
  expectRefused("id: 1\nsteps: [{panorama: {settle: 20}}]\n", "settle");
  expectRefused("id: 1\nrelease: true\nsteps: [{report: {}}]\n", "release takes no steps");
  expectRefused("id: 1\nextra: 2\nsteps: [{report: {}}]\n", "extra");
}

}  // namespace
}  // namespace vsr::control
