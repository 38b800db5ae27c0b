// SPDX-License-Identifier: GPL-2.0-or-later
// The console's commands over DDS against a stand-in rover in this process: each reaches the
// rover's topic as the rover reads it (a sequence parses as the executor parses it), the
// emergency stop and its reset set the drive's limits, the link holds commands and telemetry
// for its delays in rover time, what the console judges itself (absurd pixels and stamps) is
// refused without sending anything, naming the field, and each command's notice learns the
// rover's answer (the servo's, the drive's, the pan-tilt's refusal) without an older answer
// replacing a newer notice.
#include <atomic>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/console/console.h"
#include "vsrover/control/sequence.h"
#include "vsrover/core/image.h"
#include "vsrover/devices/kinematic_pan_tilt.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/parameters.h"
#include "vsrover/transport/sequence_channel.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"

namespace vsr::console {
namespace {

namespace tr = vsr::transport;
using nlohmann::json;

// A namespace of its own for every test (latched samples of one never reach the next).
std::string freshNamespace() {
  static std::atomic<int> n{0};
  return tr::test::testNamespace() + "_c" + std::to_string(n++);
}

// What the rover's side sees of the console's commands.
class StandInRover {
 public:
  StandInRover(const tr::Participant& p, const std::string& ns)
      : designationTopic_(p, tr::topicName(ns, tr::topic::kDesignation)),
        statusTopic_(p, tr::topicName(ns, tr::topic::kServoStatus)),
        clockTopic_(p, tr::topicName(ns, tr::topic::kClock)),
        imageTopic_(p, tr::topicName(ns, tr::topic::kLeftImage)),
        designations_(p, designationTopic_, tr::latchedQos()),
        status_(p, statusTopic_, tr::stateQos()),
        clock_(p, clockTopic_, tr::sensorQos()),
        image_(p, imageTopic_, tr::sensorQos()),
        headServer_(p, head_, tr::PanTiltServerOptions{}, ns),
        sequences_(
            p, ns, tr::kSequenceNode,
            [this](const config::Node& root) {
              sequences.push_back(control::parseSequence(root));
              return std::string("running\n");
            },
            "running: idle\n"),
        drive_(
            p, ns, "drive",
            [this](const config::Node& root) {
              driveLimits.emplace_back(root.child("max_speed").as<double>(),
                                       root.child("max_turn_rate").as<double>());
              return std::string("in force\n");
            },
            "max_speed: 0.09\nmax_turn_rate: 0.3\n") {}

  // Takes what arrived.
  void process() {
    sequences_.process();
    drive_.process();
    (void)headServer_.process();
    designations_.take([&](const tr::DesignationMsg& m, const tr::SampleMeta&) {
      designations.push_back(tr::fromMessage(m));
    });
  }
  void publishStatus(const robot::ServoStatus& s) {
    tr::Owned<tr::ServoStatusMsg> m;
    tr::toMessage(s, m);
    status_.write(*m);
  }
  void publishClock(double t) {
    tr::ClockMsg m{};
    m.clock = tr::toTimeMsg(t);
    clock_.write(m);
  }
  // A 64 x 48 left frame captured at \p t.
  void publishFrame(double t) {
    const GrayImage img(64, 48, 128);
    tr::ImageMsg m{};
    tr::viewImage(m, img, t, "camera_left");
    image_.write(m);
  }

  std::vector<robot::Designation> designations;
  std::vector<control::Sequence> sequences;
  std::vector<std::pair<double, double>> driveLimits;  // (max_speed, max_turn_rate)

 private:
  tr::Topic<tr::DesignationMsg> designationTopic_;
  tr::Topic<tr::ServoStatusMsg> statusTopic_;
  tr::Topic<tr::ClockMsg> clockTopic_;
  tr::Topic<tr::ImageMsg> imageTopic_;
  tr::Reader<tr::DesignationMsg> designations_;
  tr::Writer<tr::ServoStatusMsg> status_;
  tr::Writer<tr::ClockMsg> clock_;
  tr::Writer<tr::ImageMsg> image_;
  // The pan-tilt: pan -3 .. 3 rad, tilt -1 .. 0.5 rad.
  devices::KinematicPanTilt head_{robot::HeadLimits{-3.0, 3.0, -1.0, 0.5, 2.0}};
  tr::PanTiltServer headServer_;
  tr::ParameterServer sequences_;
  tr::ParameterServer drive_;
};

class ConsoleCommands : public ::testing::Test {
 protected:
  explicit ConsoleCommands(double uplink = 0.0, double downlink = 0.0)
      : ns_(freshNamespace()),
        rover_participant_(tr::test::testDomainOptions()),
        ground_(tr::test::testDomainOptions()),
        rover_(rover_participant_, ns_),
        console_(ground_, options(ns_, uplink, downlink)) {}

  static ConsoleOptions options(const std::string& ns, double uplink, double downlink) {
    ConsoleOptions o;
    o.ns = ns;
    o.link.uplink = uplink;
    o.link.downlink = downlink;
    return o;
  }
  // Polls both sides until \p done (\p timeout s at most).
  bool until(const std::function<bool()>& done, double timeout = 5.0) {
    return tr::test::eventually(
        [&] {
          console_.poll();
          rover_.process();
          return done();
        },
        timeout);
  }

  std::string ns_;
  tr::Participant rover_participant_;
  tr::Participant ground_;
  StandInRover rover_;
  Console console_;
};

TEST_F(ConsoleCommands, DesignationsAndSequencesReachTheRoverAsItReadsThem) {
  const CommandReceipt r = console_.designate(320.0, 240.0, 1.5, true, 2.0);
  ASSERT_TRUE(r.queued) << r.message;
  EXPECT_NE(r.message.find(": sent"), std::string::npos) << r.message;
  ASSERT_TRUE(until([&] { return !rover_.designations.empty(); }));
  const robot::Designation& d = rover_.designations.back();
  EXPECT_EQ(d.id, 1U);
  EXPECT_EQ(d.action, robot::DesignationAction::kApproach);
  EXPECT_DOUBLE_EQ(d.u, 320.0);
  EXPECT_DOUBLE_EQ(d.time, 1.5);
  EXPECT_DOUBLE_EQ(d.stoppingDistance, 2.0);

  ASSERT_TRUE(console_.uploadSequence(300.25, 200.5, 1.75, std::nan(""), {-40, 0, 40}, -8).queued);
  ASSERT_TRUE(until([&] { return !rover_.sequences.empty(); }));
  const control::Sequence& s = rover_.sequences.back();
  EXPECT_EQ(s.id, 2U);  // one count for designations and sequences
  ASSERT_TRUE(s.approach && s.panorama);
  EXPECT_DOUBLE_EQ(s.approach->u, 300.25);
  EXPECT_DOUBLE_EQ(s.approach->v, 200.5);
  EXPECT_DOUBLE_EQ(s.approach->time, 1.75);
  EXPECT_DOUBLE_EQ(s.approach->stoppingDistance, 0.0);  // not a number: none
  EXPECT_EQ(s.panorama->panDeg, (std::vector<double>{-40, 0, 40}));
  EXPECT_DOUBLE_EQ(s.panorama->tiltDeg, -8.0);
  EXPECT_TRUE(s.report);
  EXPECT_EQ(console_.state(-1e300)["designation"]["action"], "sequence");
}

TEST_F(ConsoleCommands, LookingAroundAfterArrivalReleasesTheHeadFirst) {
  robot::ServoStatus arrived;
  arrived.time = 4.0;
  arrived.state = "arrived";
  arrived.message = "approaching -> arrived";
  ASSERT_TRUE(until([&] {
    rover_.publishStatus(arrived);
    return !console_.state(-1e300)["status"].is_null();
  }));
  const CommandReceipt r = console_.lookAt(10.0, -5.0);
  ASSERT_TRUE(r.queued) << r.message;
  ASSERT_TRUE(until([&] { return !rover_.sequences.empty(); }));
  EXPECT_TRUE(rover_.sequences.back().release);
  EXPECT_FALSE(rover_.sequences.back().approach);
}

TEST_F(ConsoleCommands, EmergencyStopZeroesTheDriveLimitsUntilReset) {
  // The drive's start-up limits must have been seen before a reset can restore them.
  ASSERT_TRUE(until([&] { return console_.state(-1e300)["parameters"].contains("drive"); }));
  const CommandReceipt e = console_.emergencyStop();
  ASSERT_TRUE(e.queued) << e.message;
  EXPECT_TRUE(console_.state(-1e300)["emergency_stop"].get<bool>());
  const CommandReceipt refused = console_.designate(1.0, 1.0, 1.0, true, 0.0);
  EXPECT_FALSE(refused.queued);
  EXPECT_NE(refused.message.find("emergency stop in force"), std::string::npos);
  EXPECT_FALSE(console_.uploadSequence(1.0, 1.0, 1.0, 0.0, {0.0}, 0.0).queued);
  ASSERT_TRUE(until([&] { return !rover_.driveLimits.empty() && !rover_.designations.empty(); }));
  EXPECT_EQ(rover_.driveLimits.back(), std::make_pair(0.0, 0.0));
  EXPECT_EQ(rover_.designations.back().action, robot::DesignationAction::kCancel);

  const CommandReceipt reset = console_.resetEmergencyStop();
  ASSERT_TRUE(reset.queued) << reset.message;
  ASSERT_TRUE(until([&] { return rover_.driveLimits.size() == 2; }));
  EXPECT_EQ(rover_.driveLimits.back(), std::make_pair(0.09, 0.3));
  EXPECT_FALSE(console_.resetEmergencyStop().queued);  // none in force
  EXPECT_TRUE(console_.designate(1.0, 1.0, 1.0, false, 0.0).queued);
}

TEST_F(ConsoleCommands, RefusesWhatItCanJudgeWithoutSendingIt) {
  const double nan = std::nan("");
  EXPECT_FALSE(console_.designate(nan, 1.0, 1.0, false, 0.0).queued);
  EXPECT_FALSE(console_.lookAt(nan, 0.0).queued);
  EXPECT_FALSE(console_.uploadSequence(1.0, 1.0, 1.0, 0.0, {}, 0.0).queued);
  const CommandReceipt list = console_.setServoParameters("- 1\n- 2\n");
  EXPECT_FALSE(list.queued);
  EXPECT_NE(list.message.find("YAML mapping"), std::string::npos) << list.message;
  EXPECT_FALSE(console_.setServoParameters("{unclosed").queued);
  EXPECT_FALSE(console_.resetEmergencyStop().queued);
  EXPECT_TRUE(console_.state(-1e300)["link"]["uplink"].empty());
}

// Whether \p text contains \p part.
bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(ConsoleCommands, AbsurdStampsAndPixelsAreRefusedNamingTheFieldAndItsValue) {
  // A stamp no DDS time stamp can carry: refused here, not sent to be read as t = 0 on board.
  const CommandReceipt huge = console_.designate(320.0, 240.0, 1e308, false, 0.0);
  EXPECT_FALSE(huge.queued);
  EXPECT_TRUE(has(huge.message, "stamp = 1e+308 s is outside 0 .. 2147483647 s")) << huge.message;
  EXPECT_FALSE(has(huge.message, "0.000")) << huge.message;
  EXPECT_EQ(huge.notice.outcome, NoticeOutcome::kRefused);
  EXPECT_EQ(huge.notice.message, huge.message);
  const CommandReceipt nan = console_.designate(320.0, 240.0, std::nan(""), false, 0.0);
  EXPECT_TRUE(has(nan.message,
                  "stamp (the capture time of the frame designated in) is not a finite number"))
      << nan.message;
  EXPECT_TRUE(
      has(console_.designate(320.0, 240.0, -1.0, false, 0.0).message, "stamp = -1 s is outside"));
  EXPECT_TRUE(
      has(console_.designate(1e308, 240.0, 1.0, false, 0.0).message, "u = 1e+308 is outside"));
  EXPECT_TRUE(has(console_.uploadSequence(1.0, 1.0, 1e308, 0.0, {0.0}, 0.0).message,
                  "stamp = 1e+308 s is outside"));
  EXPECT_TRUE(has(console_.uploadSequence(1.0, 1.0, 1.0, 0.0, {0.0, std::nan("")}, 0.0).message,
                  "pan_deg[1] is not a finite number"));
  EXPECT_TRUE(has(console_.lookAt(0.0, std::nan("")).message, "tilt_deg is not a finite number"));

  // Once a frame came down (64 x 48, captured at 12.5 s) the pixel and the stamp must fit it.
  ASSERT_TRUE(until([&] {
    rover_.publishFrame(12.5);
    return console_.state(-1e300)["image"]["seq"].get<int>() > 0;
  }));
  const CommandReceipt off = console_.designate(65.0, 10.0, 12.5, false, 0.0);
  EXPECT_TRUE(has(off.message, "u = 65 is outside the latest frame (0 .. 64)")) << off.message;
  const CommandReceipt future = console_.designate(10.0, 10.0, 13.0, false, 0.0);
  EXPECT_TRUE(
      has(future.message, "stamp = 13 s is after the latest frame that came down (t = 12.5 s)"))
      << future.message;
  EXPECT_TRUE(console_.state(-1e300)["link"]["uplink"].empty());  // nothing of these was sent
  EXPECT_TRUE(console_.designate(10.0, 10.0, 12.5, false, 0.0).queued);
}

TEST_F(ConsoleCommands, AnOlderCommandsAnswerDoesNotReplaceTheNewestNotice) {
  ASSERT_TRUE(until([&] { return console_.state(-1e300)["parameters"].contains("drive"); }));
  const CommandReceipt d = console_.designate(320.0, 240.0, 1.5, false, 0.0);
  ASSERT_TRUE(until([&] { return !rover_.designations.empty(); }));
  // Reached the rover: still pending, waiting for the servo.
  json n = console_.state(-1e300)["notices"]["command"];
  EXPECT_EQ(n["id"], d.notice.id);
  EXPECT_EQ(n["outcome"], "pending");
  EXPECT_TRUE(has(n["message"].get<std::string>(), "reached the rover")) << n.dump();

  const CommandReceipt e = console_.emergencyStop();
  const CommandReceipt refused = console_.designate(10.0, 10.0, 1.5, false, 0.0);
  ASSERT_FALSE(refused.queued);
  EXPECT_GT(refused.notice.id, e.notice.id);
  EXPECT_GT(e.notice.id, d.notice.id);
  // The servo's answer to the first designation and the drive's to the emergency stop come down
  // after the refusal: they change their own notices, not the newest one.
  robot::ServoStatus s;
  s.time = 2.0;
  s.state = "fixating";
  s.message = "designation 1 accepted: fixate (320.0, 240.0)";
  ASSERT_TRUE(until([&] {
    rover_.publishStatus(s);
    const json st = console_.state(-1e300);
    return !st["status"].is_null() && st["status"]["message"] == s.message &&
           !rover_.driveLimits.empty() && st["parameters"]["drive"]["revision"] == 1;
  }));
  n = console_.state(-1e300)["notices"]["command"];
  EXPECT_EQ(n["id"], refused.notice.id);
  EXPECT_EQ(n["outcome"], "refused");
  EXPECT_TRUE(has(n["message"].get<std::string>(), "emergency stop in force")) << n.dump();
  EXPECT_EQ(n["seq"], refused.notice.seq);  // unchanged since it was posted
}

TEST_F(ConsoleCommands, TheEmergencyStopsNoticeLearnsTheDrivesAnswer) {
  ASSERT_TRUE(until([&] { return console_.state(-1e300)["parameters"].contains("drive"); }));
  const CommandReceipt e = console_.emergencyStop();
  ASSERT_TRUE(e.queued) << e.message;
  json n;
  ASSERT_TRUE(until([&] {
    n = console_.state(-1e300)["notices"]["command"];
    return n["id"] == e.notice.id && n["outcome"] == "accepted";
  })) << n.dump();
  EXPECT_EQ(n["message"], "rover: drive parameters revision 1 (emergency stop) accepted, in force");
}

TEST_F(ConsoleCommands, ALookAroundThePanTiltRefusesIsShownAsARefusal) {
  ASSERT_TRUE(until([&] { return !console_.state(-1e300)["head"].is_null(); }));
  const CommandReceipt r = console_.lookAt(0.0, 80.0);  // tilt 1.396 rad, above the head's 0.5
  ASSERT_TRUE(r.queued) << r.message;
  json n;
  ASSERT_TRUE(until([&] {
    n = console_.state(-1e300)["notices"]["command"];
    return n["id"] == r.notice.id && n["outcome"] != "pending";
  })) << n.dump();
  EXPECT_EQ(n["outcome"], "refused");
  const std::string m = n["message"].get<std::string>();
  EXPECT_TRUE(
      has(m,
          "head to pan 0 deg, tilt 80 deg: refused by the pan-tilt: tilt angle = 1.39626 rad "
          "is outside -1 .. 0.5 rad"))
      << m;

  const CommandReceipt ok = console_.lookAt(10.0, -5.0);
  ASSERT_TRUE(until([&] {
    n = console_.state(-1e300)["notices"]["command"];
    return n["id"] == ok.notice.id && n["outcome"] != "pending";
  })) << n.dump();
  EXPECT_EQ(n["outcome"], "accepted");
  EXPECT_EQ(n["message"], "head to pan 10 deg, tilt -5 deg: accepted by the pan-tilt");
}

TEST_F(ConsoleCommands, ParameterSetsThatAreNotYamlAreRefusedWithoutLibraryNames) {
  const CommandReceipt bad = console_.setServoParameters("track: {accept: [1, 2");
  EXPECT_FALSE(bad.queued);
  EXPECT_EQ(bad.notice.box, NoticeBox::kParameters);
  EXPECT_TRUE(has(bad.message, "refused by the console: the parameter set is not YAML at line 1"))
      << bad.message;
  EXPECT_FALSE(has(bad.message, "yaml-cpp")) << bad.message;
  // A parameter notice goes to its own box: the command box has none.
  const json notices = console_.state(-1e300)["notices"];
  EXPECT_EQ(notices["parameters"]["id"], bad.notice.id);
  EXPECT_TRUE(notices["command"].is_null());
}

class DelayedConsole : public ConsoleCommands {
 protected:
  DelayedConsole() : ConsoleCommands(10.0, 5.0) {}
  // Publishes the rover's clock until the console runs on it.
  void clockAt(double t) {
    ASSERT_TRUE(until([&] {
      rover_.publishClock(t);
      return console_.now() == t;
    })) << "the console never saw clock "
        << t;
  }
};

TEST_F(DelayedConsole, TheLinkHoldsCommandsAndTelemetryForItsDelaysInRoverTime) {
  clockAt(100.0);
  EXPECT_TRUE(console_.state(-1e300)["sim_clock"].get<bool>());
  const CommandReceipt r = console_.designate(320.0, 240.0, 99.0, false, 0.0);
  ASSERT_TRUE(r.queued);
  EXPECT_DOUBLE_EQ(r.due, 110.0);
  robot::ServoStatus s;
  s.time = 100.0;
  s.state = "idle";
  s.message = "waiting";
  // Up: nothing reaches the rover before rover time 110. Down: the status written now is on
  // the downlink, not on the page, until 105.
  EXPECT_FALSE(until(
      [&] {
        rover_.publishStatus(s);
        return !rover_.designations.empty() || !console_.state(-1e300)["status"].is_null();
      },
      1.0));
  EXPECT_EQ(console_.state(-1e300)["link"]["uplink"].size(), 1U);

  // Received at rover time 100 at the latest (the clock did not move), shown at 105.
  clockAt(105.0);
  EXPECT_FALSE(console_.state(-1e300)["status"].is_null());
  EXPECT_TRUE(rover_.designations.empty());
  clockAt(110.0);
  ASSERT_TRUE(until([&] { return !rover_.designations.empty(); }));
  EXPECT_EQ(rover_.designations.back().id, 1U);
  EXPECT_TRUE(console_.state(-1e300)["link"]["uplink"].empty());
}

}  // namespace
}  // namespace vsr::console
