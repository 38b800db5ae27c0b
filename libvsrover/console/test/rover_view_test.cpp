// SPDX-License-Identifier: GPL-2.0-or-later
// The console's view of the rover: what became of the designation sent last, the thinned and
// bounded time series, the log, the servo's fields, the template's window and the truth.
#include "vsrover/console/rover_view.h"

#include <string>

#include <gtest/gtest.h>

namespace vsr::console {
namespace {

using nlohmann::json;

robot::ServoStatus status(double t, const std::string& state, const std::string& message) {
  robot::ServoStatus s;
  s.time = t;
  s.state = state;
  s.message = message;
  s.tracking = true;
  s.score = 0.9;
  s.range = 5.0;
  return s;
}

TEST(RoverView, TheDesignationSentLastLearnsItsOutcomeFromTheServo) {
  RoverView view(1000);
  view.designationSent(3, 320.0, 240.0, 1.5, "fixate");
  EXPECT_EQ(view.toJson(-1e300)["designation"]["outcome"], "pending");
  // Another designation's message, and one whose id only starts with 3, change nothing.
  view.deliver(status(1.6, "idle", "designation 2 accepted: fixate"), 2.0);
  view.deliver(status(1.7, "idle", "designation 31 refused: too old"), 2.1);
  EXPECT_EQ(view.toJson(-1e300)["designation"]["outcome"], "pending");
  view.deliver(status(1.8, "fixating", "designation 3 accepted: fixate (320.0, 240.0)"), 2.2);
  json d = view.toJson(-1e300)["designation"];
  EXPECT_EQ(d["id"], 3);
  EXPECT_EQ(d["action"], "fixate");
  EXPECT_EQ(d["outcome"], "accepted");
  EXPECT_EQ(d["message"], "designation 3 accepted: fixate (320.0, 240.0)");

  view.designationSent(4, 10.0, 10.0, 2.0, "sequence");
  view.deliver(status(2.1, "idle", "designation 4 refused: patch has too little texture"), 2.5);
  d = view.toJson(-1e300)["designation"];
  EXPECT_EQ(d["action"], "sequence");
  EXPECT_EQ(d["outcome"], "refused");
}

TEST(RoverView, StatusHistoryIsThinnedButKeepsEveryStateChange) {
  RoverView view(1000);
  view.deliver(status(0.0, "fixating", "a"), 0.0);
  view.deliver(status(0.1, "fixating", "a"), 0.1);     // within 0.2 s: thinned
  view.deliver(status(0.25, "fixating", "a"), 0.25);   // kept
  view.deliver(status(0.3, "approaching", "b"), 0.3);  // a new state: kept at once
  const json all = view.toJson(-1e300)["history"];
  ASSERT_EQ(all["t"].size(), 3U);
  EXPECT_DOUBLE_EQ(all["t"][2].get<double>(), 0.3);
  EXPECT_EQ(all["state"][2], "approaching");
  const json after = view.toJson(0.1)["history"];
  ASSERT_EQ(after["t"].size(), 2U);
  EXPECT_DOUBLE_EQ(after["t"][0].get<double>(), 0.25);
  // A status that is not tracking has no score; none without a range has no range.
  robot::ServoStatus lost = status(1.0, "searching", "lost");
  lost.tracking = false;
  lost.range = 0.0;
  view.deliver(lost, 1.0);
  const json h = view.toJson(0.5)["history"];
  EXPECT_TRUE(h["score"][0].is_null());
  EXPECT_TRUE(h["range"][0].is_null());
}

TEST(RoverView, LogsEachNewServoMessageOnce) {
  RoverView view(1000);
  view.deliver(status(0.0, "idle", "waiting"), 5.0);
  view.deliver(status(0.5, "idle", "waiting"), 5.5);
  view.deliver(status(1.0, "fixating", "idle -> fixating"), 6.0);
  const json log = view.toJson(-1e300)["log"];
  ASSERT_EQ(log.size(), 2U);
  EXPECT_EQ(log[0]["source"], "rover");
  EXPECT_EQ(log[0]["text"], "[idle] waiting");
  EXPECT_DOUBLE_EQ(log[1]["t"].get<double>(), 6.0);  // the console's time, not the rover's
}

TEST(RoverView, SeriesBeyondTheLimitDropTheirOldestQuarter) {
  RoverView view(100);
  for (int i = 0; i <= 100; ++i) {
    transport::SimTruth t;
    t.time = i;  // 1 s apart: every one is a trajectory point
    t.x = i;
    view.deliver(t, i);
  }
  const json traj = view.toJson(-1e300)["trajectory"];
  ASSERT_EQ(traj["x"].size(), 76U);
  EXPECT_DOUBLE_EQ(traj["x"][0].get<double>(), 25.0);
}

TEST(RoverView, ReadsTheServoFieldsThePageEdits) {
  const json f = RoverView::servoFields(
      "drive: {stop_distance: 2.5}\nlimits: {max_speed: 0.09}\n"
      "track: {template_size: [32, 30], front_end: {subsample: [320, 240], dog: [3, 9]},\n"
      "        refresh: {policy: never}}\n");
  EXPECT_DOUBLE_EQ(f["stop_distance"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(f["max_speed"].get<double>(), 0.09);
  EXPECT_EQ(f["template_size"], json({32.0, 30.0}));
  EXPECT_EQ(f["refresh_policy"], "never");
  EXPECT_FALSE(f.contains("min_score"));
  EXPECT_TRUE(RoverView::servoFields("{unclosed").empty());
}

TEST(RoverView, TheTemplateWindowIsScaledFromTrackerPixels) {
  RoverView view(1000);
  EXPECT_FALSE(view.templateWindow());  // no frame, no status
  view.deliver(DownImage{1.0, 640, 480, "jpeg bytes"}, 1.0);
  robot::ServoStatus s = status(1.0, "fixating", "");
  s.tracking = false;
  view.deliver(s, 1.0);
  EXPECT_FALSE(view.templateWindow());  // nothing tracked
  s.tracking = true;
  s.u = 300.0;
  s.v = 200.0;
  view.deliver(s, 1.1);
  std::optional<TemplateWindow> w = view.templateWindow();
  ASSERT_TRUE(w);
  EXPECT_EQ(w->width, 64);  // the default before the servo's parameters came down
  EXPECT_EQ(w->height, 60);
  transport::ParameterAnswer a;
  a.accepted = true;
  a.effectiveYaml = "track: {template_size: [16, 12], front_end: {subsample: [320, 240]}}\n";
  view.deliver(DownAnswer{"servo", a}, 1.2);
  w = view.templateWindow();
  ASSERT_TRUE(w);
  EXPECT_EQ(w->jpeg, "jpeg bytes");
  EXPECT_DOUBLE_EQ(w->u, 300.0);
  EXPECT_EQ(w->width, 32);
  EXPECT_EQ(w->height, 24);
  EXPECT_EQ(view.toJson(-1e300)["parameters"]["servo"]["fields"]["template_size"],
            json({16.0, 12.0}));
}

TEST(RoverView, TruthForThePageAndForReports) {
  RoverView view(1000);
  EXPECT_TRUE(view.truthJson().is_null());
  EXPECT_TRUE(view.toJson(-1e300)["truth"].is_null());
  transport::SimTruth t;
  t.time = 3.0;
  t.odometer = 1.25;
  t.groundDistance = 4.0;
  t.targetInImage = true;
  view.deliver(t, 3.0);
  EXPECT_DOUBLE_EQ(view.truthJson()["ground_distance"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(view.truthJson()["odometer"].get<double>(), 1.25);
  const json page = view.toJson(-1e300)["truth"];
  EXPECT_TRUE(page["target_in_image"].get<bool>());
  EXPECT_FALSE(page.contains("ground_distance"));
}

}  // namespace
}  // namespace vsr::console
