// SPDX-License-Identifier: GPL-2.0-or-later
// The operator's link (delay lines in simulated time) and the on-board command sequences'
// rules of form (what parseSequence accepts and refuses, and why).
#include "link.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vsrover/config/yaml.h"
#include "vsrover/core/error.h"
#include "vsrover_servo/sequence.h"

namespace vsr::operatorapp {
namespace {

TEST(DelayLine, ReleasesEachItemOnceAfterItsDelayInOrder) {
  DelayLine<std::string> line(360.0);
  line.push(10.0, "designate");
  line.push(12.5, "drive");
  std::vector<std::string> out;
  std::vector<double> entered;
  auto take = [&](std::string s, double t) {
    out.push_back(std::move(s));
    entered.push_back(t);
  };
  EXPECT_EQ(line.release(369.9, take), 0);
  EXPECT_EQ(line.size(), 2U);
  EXPECT_EQ(line.release(370.0, take), 1);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0], "designate");
  EXPECT_DOUBLE_EQ(entered[0], 10.0);
  EXPECT_EQ(line.entries().front().due, 372.5);
  // A clock that went back (a restarted world) holds the rest until their time comes again.
  EXPECT_EQ(line.release(5.0, take), 0);
  EXPECT_EQ(line.release(1000.0, take), 1);
  EXPECT_EQ(out.back(), "drive");
  EXPECT_EQ(line.release(2000.0, take), 0);
  EXPECT_TRUE(line.empty());
}

TEST(DelayLine, ZeroDelayPassesAtOnce) {
  DelayLine<int> line;
  line.push(3.0, 7);
  int got = 0;
  EXPECT_EQ(line.release(3.0, [&](int v, double) { got = v; }), 1);
  EXPECT_EQ(got, 7);
}

TEST(LinkOptions, NamesTheBadDelay) {
  LinkOptions o;
  o.uplink = 360.0;
  o.downlink = 360.0;
  EXPECT_NO_THROW(o.validate());
  o.downlink = -1.0;
  try {
    o.validate();
    FAIL() << "a negative delay passed";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("downlink delay"), std::string::npos) << e.what();
  }
  o.downlink = 0.0;
  o.uplink = 1e5;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

config::Node yaml(const std::string& text) {
  return config::parse(text, "sequence");
}

TEST(Sequence, ParsesApproachPanoramaReport) {
  const servoapp::Sequence s = servoapp::parseSequence(
      yaml("id: 9\nsteps:\n  - approach: {u: 320.5, v: 200, time: 12.25, stopping_distance: 2.5}\n"
           "  - panorama: {pan_deg: [-45, 0, 45], tilt_deg: -12, settle: 0.3}\n  - report: {}\n"));
  EXPECT_EQ(s.id, 9U);
  EXPECT_FALSE(s.release);
  ASSERT_TRUE(s.approach);
  EXPECT_EQ(s.approach->id, 9U);
  EXPECT_EQ(s.approach->action, transport::DesignationAction::kApproach);
  EXPECT_DOUBLE_EQ(s.approach->u, 320.5);
  EXPECT_DOUBLE_EQ(s.approach->v, 200.0);
  EXPECT_DOUBLE_EQ(s.approach->time, 12.25);
  EXPECT_DOUBLE_EQ(s.approach->stoppingDistance, 2.5);
  ASSERT_TRUE(s.panorama);
  EXPECT_EQ(s.panorama->panDeg, (std::vector<double>{-45, 0, 45}));
  EXPECT_DOUBLE_EQ(s.panorama->tiltDeg, -12.0);
  EXPECT_DOUBLE_EQ(s.panorama->settle, 0.3);
  EXPECT_TRUE(s.report);

  const servoapp::Sequence r = servoapp::parseSequence(yaml("id: 10\nrelease: true\n"));
  EXPECT_TRUE(r.release);
  EXPECT_FALSE(r.approach);
}

void expectRefused(const std::string& text, const std::string& why) {
  try {
    (void)servoapp::parseSequence(yaml(text));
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
}  // namespace vsr::operatorapp
