// SPDX-License-Identifier: GPL-2.0-or-later
// The console's view of the rover: what became of the designation sent last, the thinned and
// bounded time series, the log, the servo's fields, the template's window and the truth; the
// notices (ids and sequence numbers, the newest per box) and what the servo's, a node's and the
// pan-tilt's answers do to them.
#include "vsrover/console/rover_view.h"

#include <cstddef>
#include <cstdint>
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

TEST(NoticeBoard, TheNewestOfEachBoxIsTheHighestIdAndEveryChangeBumpsTheSequence) {
  NoticeBoard board;
  EXPECT_EQ(board.newest(NoticeBox::kCommand), nullptr);
  EXPECT_TRUE(board.toJson()["command"].is_null());
  const Notice a = board.post(1.0, NoticeBox::kCommand, NoticeOutcome::kPending, "a: sent");
  const Notice p = board.post(1.5, NoticeBox::kParameters, NoticeOutcome::kPending, "p: sent");
  const Notice b = board.post(2.0, NoticeBox::kCommand, NoticeOutcome::kRefused, "b: refused");
  EXPECT_LT(a.id, p.id);
  EXPECT_LT(p.id, b.id);
  EXPECT_LT(a.seq, b.seq);
  // The older notice changes (its answer came down): a new sequence number, but it is not the
  // newest of its box.
  ASSERT_TRUE(board.update(a.id, 3.0, NoticeOutcome::kAccepted, "a: accepted"));
  const Notice* a2 = board.find(a.id);
  ASSERT_NE(a2, nullptr);
  EXPECT_GT(a2->seq, b.seq);
  EXPECT_EQ(a2->outcome, NoticeOutcome::kAccepted);
  EXPECT_EQ(board.newest(NoticeBox::kCommand)->id, b.id);
  const json j = board.toJson();
  EXPECT_EQ(j["command"]["id"], b.id);
  EXPECT_EQ(j["command"]["outcome"], "refused");
  EXPECT_EQ(j["command"]["message"], "b: refused");
  EXPECT_EQ(j["parameters"]["id"], p.id);
  EXPECT_EQ(j["parameters"]["box"], "parameters");
  // Only the latest kKept are kept; an update to a dropped one is refused.
  for (std::size_t i = 0; i < NoticeBoard::kKept; ++i) {
    (void)board.post(4.0, NoticeBox::kCommand, NoticeOutcome::kPending, "more");
  }
  EXPECT_EQ(board.find(a.id), nullptr);
  EXPECT_FALSE(board.update(a.id, 5.0, NoticeOutcome::kRefused, "late"));
}

TEST(RoverView, AnAnswerChangesItsOwnNoticeAndNotTheNewest) {
  RoverView view(1000);
  const std::uint64_t a =
      view.notices().post(1.0, NoticeBox::kCommand, NoticeOutcome::kPending, "designation 3").id;
  view.awaitDesignation(3, a);
  const std::uint64_t b = view.notices()
                              .post(1.1, NoticeBox::kCommand, NoticeOutcome::kRefused,
                                    "refused by the console: emergency stop in force")
                              .id;
  // Another designation's answer, and a message about designation 3 that is no answer, change
  // nothing.
  view.deliver(status(1.2, "idle", "designation 2 accepted: fixate"), 1.2);
  view.deliver(status(1.3, "idle", "designation 3 is being served"), 1.3);
  EXPECT_EQ(view.notices().find(a)->outcome, NoticeOutcome::kPending);
  view.deliver(status(1.4, "fixating", "designation 3 refused: patch has too little texture"), 1.4);
  EXPECT_EQ(view.notices().find(a)->outcome, NoticeOutcome::kRefused);
  EXPECT_EQ(view.notices().find(a)->message, "designation 3 refused: patch has too little texture");
  const json n = view.toJson(-1e300)["notices"]["command"];
  EXPECT_EQ(n["id"], b);
  EXPECT_EQ(n["message"], "refused by the console: emergency stop in force");
}

TEST(RoverView, ParameterAnswersResolveTheNoticeOfTheirRevision) {
  RoverView view(1000);
  const std::uint64_t p =
      view.notices()
          .post(1.0, NoticeBox::kParameters, NoticeOutcome::kPending, "servo parameters")
          .id;
  view.awaitParameterAnswer("servo", 2, p, "", false);
  const std::uint64_t q =
      view.notices().post(1.0, NoticeBox::kCommand, NoticeOutcome::kPending, "sequence 5").id;
  view.awaitParameterAnswer("sequence", 1, q, "sequence 5", true);
  transport::ParameterAnswer a;
  a.revision = 1;  // another revision of the servo's: not this notice's
  a.accepted = true;
  view.deliver(DownAnswer{"servo", a}, 1.1);
  EXPECT_EQ(view.notices().find(p)->outcome, NoticeOutcome::kPending);
  a.revision = 2;
  a.accepted = false;
  a.message = "tracker option accept.minScore = 7 is outside [0.5, 1]";
  view.deliver(DownAnswer{"servo", a}, 1.2);
  EXPECT_EQ(view.notices().find(p)->outcome, NoticeOutcome::kRefused);
  EXPECT_EQ(view.notices().find(p)->message,
            "rover: servo parameters revision 2 refused: tracker option accept.minScore = 7 is "
            "outside [0.5, 1]");
  // A sequence's acceptance by its node leaves the notice to the servo's answer.
  a.revision = 1;
  a.accepted = true;
  view.deliver(DownAnswer{"sequence", a}, 1.3);
  EXPECT_EQ(view.notices().find(q)->outcome, NoticeOutcome::kPending);
}

TEST(RoverView, ThePanTiltsRejectionRefusesTheLookAroundCommand) {
  RoverView view(1000);
  transport::HeadStatusReport before;
  before.accepted = 10;
  before.rejected = 2;
  const std::uint64_t n =
      view.notices().post(1.0, NoticeBox::kCommand, NoticeOutcome::kPending, "head").id;
  view.awaitHeadAnswer(n, "head to pan 0 deg, tilt 80 deg", 0.0, 1.4, before);
  transport::HeadStatusReport r = before;  // a status from before the command: no change
  r.lastRejection = "an older rejection";
  view.deliver(r, 1.1);
  EXPECT_EQ(view.notices().find(n)->outcome, NoticeOutcome::kPending);
  r.rejected = 3;
  r.lastRejection = "tilt angle = 1.4 rad is outside -1 .. 0.5 rad";
  view.deliver(r, 1.2);
  EXPECT_EQ(view.notices().find(n)->outcome, NoticeOutcome::kRefused);
  EXPECT_EQ(view.notices().find(n)->message,
            "head to pan 0 deg, tilt 80 deg: refused by the pan-tilt: tilt angle = 1.4 rad is "
            "outside -1 .. 0.5 rad");

  // Accepted: its accepted count rose and it holds a position target at those angles.
  const std::uint64_t m =
      view.notices().post(2.0, NoticeBox::kCommand, NoticeOutcome::kPending, "head").id;
  view.awaitHeadAnswer(m, "head to pan 10 deg, tilt 0 deg", 0.17, 0.0, r);
  transport::HeadStatusReport s = r;
  s.accepted = 11;
  s.mode = transport::HeadMode::kRate;  // someone else's rate command
  view.deliver(s, 2.1);
  EXPECT_EQ(view.notices().find(m)->outcome, NoticeOutcome::kPending);
  s.accepted = 12;
  s.mode = transport::HeadMode::kPosition;
  s.targetPan = 0.17;
  s.targetTilt = 0.0;
  view.deliver(s, 2.2);
  EXPECT_EQ(view.notices().find(m)->outcome, NoticeOutcome::kAccepted);
  EXPECT_EQ(view.notices().find(m)->message,
            "head to pan 10 deg, tilt 0 deg: accepted by the pan-tilt");
}

}  // namespace
}  // namespace vsr::console
