// SPDX-License-Identifier: GPL-2.0-or-later
// The world's side of lockstep time, in one process over the loopback domain: without an answer
// the world advances after the timeout; an answer stamped with the frame's time advances it as
// soon as its drive command has reached the world's drive (or after command_wait when it never
// does); device states behind the frame hold its publication back until they catch up.
#include "vsrover/simrover/lockstep.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "test_domain.h"

#include "vsrover/core/error.h"
#include "vsrover/devices/kinematic_drive.h"
#include "vsrover/transport/topics.h"

namespace vsr::simrover {
namespace {

namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class LockstepTest : public ::testing::Test {
 protected:
  LockstepTest()
      : participant_(tr::test::testDomainOptions()),
        drive_(participant_, base_, tr::DriveServerOptions{}, worldNs_),
        statusTopic_(participant_, tr::topicName(ns_, tr::topic::kServoStatus)),
        status_(participant_, statusTopic_, tr::stateQos()),
        waitset_(participant_) {}

  // Polls until poll() asks for something other than waiting (or \p limit seconds pass),
  // waiting on the lockstep's readers as the world does. Checks every wait on the way.
  LockstepAction pollUntilAction(Lockstep& lockstep, double time, double limit) {
    const auto start = Clock::now();
    while (secondsSince(start) < limit) {
      const LockstepStep next = lockstep.poll(time, drive_);
      if (next.action != LockstepAction::kWait) return next.action;
      // A wait never outlasts the longest of the bounds.
      const LockstepOptions& o = lockstep.options();
      EXPECT_GE(next.wait, 0.0);
      EXPECT_LE(next.wait, std::max({o.timeout, o.stateWait, o.commandWait, o.grace}) + 1e-9);
      if (next.wait > 0.0) waitset_.wait(std::min(next.wait, 0.01));
    }
    return LockstepAction::kWait;
  }

  // A lockstep on \p o with its frame at \p time published (no device process publishes states
  // in the namespace, so the frame goes out at once): it now waits for the controller's answer.
  std::unique_ptr<Lockstep> frameOut(const LockstepOptions& o, double time) {
    auto lockstep = std::make_unique<Lockstep>(participant_, ns_, o);
    lockstep->attach(waitset_);
    EXPECT_TRUE(status_.waitForReaders(1, 5.0));
    lockstep->advanced();
    EXPECT_EQ(lockstep->poll(time, drive_).action, LockstepAction::kPublishFrame);
    lockstep->framePublished();
    return lockstep;
  }

  void answer(double stamp, double v) {
    tr::Owned<tr::ServoStatusMsg> m;
    m->header.stamp = tr::toTimeMsg(stamp);
    tr::setString(m->header.frame_id, "base_link");
    tr::setString(m->state, "approaching");
    tr::setString(m->message, "");
    m->v_command = v;
    status_.write(*m);
  }

  const std::string ns_ = tr::test::testNamespace();
  const std::string worldNs_ = tr::test::testNamespace() + "w";
  tr::Participant participant_;
  devices::KinematicDriveBase base_;
  tr::DriveServer drive_;  // The world's own drive: its command in force is 0, 0.
  tr::Topic<tr::ServoStatusMsg> statusTopic_;
  tr::Writer<tr::ServoStatusMsg> status_;
  tr::WaitSet waitset_;
};

TEST_F(LockstepTest, WithoutAnAnswerTheWorldAdvancesAfterTheTimeout) {
  LockstepOptions o;
  o.timeout = 0.15;
  const std::unique_ptr<Lockstep> lockstep = frameOut(o, 0.0);
  const auto published = Clock::now();
  EXPECT_EQ(pollUntilAction(*lockstep, 0.0, 5.0), LockstepAction::kAdvance);
  EXPECT_GE(secondsSince(published), o.timeout - 1e-3);
  EXPECT_EQ(lockstep->timeouts(), 1U);
  EXPECT_EQ(lockstep->answers(), 0U);
}

TEST_F(LockstepTest, AnAnswerStampedWithTheFrameAdvancesItOnceTheDriveHasTheCommand) {
  LockstepOptions o;
  o.timeout = 10.0;  // an advance well before this is the answer's doing
  const std::unique_ptr<Lockstep> lockstep = frameOut(o, 2.0);
  // An answer to an earlier frame is no answer to this one.
  answer(1.9, 0.0);
  EXPECT_EQ(pollUntilAction(*lockstep, 2.0, 0.3), LockstepAction::kWait);
  // The answer to this frame commands a standstill, which the world's drive already has.
  const auto answered = Clock::now();
  answer(2.0, 0.0);
  EXPECT_EQ(pollUntilAction(*lockstep, 2.0, 5.0), LockstepAction::kAdvance);
  EXPECT_LT(secondsSince(answered), 3.0);
  EXPECT_EQ(lockstep->answers(), 1U);
  EXPECT_EQ(lockstep->timeouts(), 0U);
}

TEST_F(LockstepTest, ACommandThatNeverReachesTheDriveIsWaitedForAtMostCommandWait) {
  LockstepOptions o;
  o.timeout = 10.0;
  o.commandWait = 0.2;
  const std::unique_ptr<Lockstep> lockstep = frameOut(o, 3.0);
  const auto answered = Clock::now();
  answer(3.0, 0.05);  // the world's drive never gets 0.05 m/s: nobody sends it
  EXPECT_EQ(pollUntilAction(*lockstep, 3.0, 5.0), LockstepAction::kAdvance);
  EXPECT_GE(secondsSince(answered), o.commandWait - 1e-3);
  EXPECT_EQ(lockstep->answers(), 1U);
  EXPECT_EQ(lockstep->timeouts(), 0U);
}

TEST_F(LockstepTest, DeviceStatesBehindTheFrameHoldItBack) {
  LockstepOptions o;
  o.stateWait = 0.3;
  Lockstep lockstep(participant_, ns_, o);
  lockstep.attach(waitset_);
  const tr::Topic<tr::DriveStateMsg> stateTopic(participant_,
                                                tr::topicName(ns_, tr::topic::kDriveState));
  const tr::Writer<tr::DriveStateMsg> state(participant_, stateTopic, tr::stateQos());
  ASSERT_TRUE(state.waitForReaders(1, 5.0));
  const auto writeState = [&](double stamp) {
    tr::Owned<tr::DriveStateMsg> m;
    m->header.stamp = tr::toTimeMsg(stamp);
    tr::setString(m->header.frame_id, "base_link");
    tr::setString(m->stop_reason, "");
    tr::setString(m->last_rejection, "");
    state.write(*m);
  };
  // The drive process still shows 0.9 s when the frame is at 1.0 s: held for stateWait.
  writeState(0.9);
  lockstep.advanced();
  auto start = Clock::now();
  EXPECT_EQ(pollUntilAction(lockstep, 1.0, 5.0), LockstepAction::kPublishFrame);
  EXPECT_GE(secondsSince(start), o.stateWait - 1e-3);
  lockstep.framePublished();
  // Caught up with the next frame's time: it goes out without the wait.
  writeState(1.1);
  lockstep.advanced();
  start = Clock::now();
  EXPECT_EQ(pollUntilAction(lockstep, 1.1, 5.0), LockstepAction::kPublishFrame);
  EXPECT_LT(secondsSince(start), o.stateWait);
}

TEST(LockstepOptions, ValidateNamesTheField) {
  LockstepOptions o;
  o.grace = 0.5;
  try {
    o.validate();
    FAIL() << "grace 0.5 s accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("grace"), std::string::npos) << e.what();
  }
  o = LockstepOptions{};
  o.timeout = 0.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

}  // namespace
}  // namespace vsr::simrover
