// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-drive's fail-safe across processes: the base stops within twice its deadline (0.3 s
// command timeout -> 0.6 s) when the commanding process is killed with SIGKILL, when its writer
// is deleted, and when its commands just stop; it does not move again until fresh commands
// come; out-of-range, duplicate and late commands are never applied.
//
// The stop latencies are behavioural bounds (the requirement itself), measured and printed.
#include <cstdio>

#include <gtest/gtest.h>

#include "harness.h"

namespace vsr::ddstest {
namespace {

using transport::DriveReport;

constexpr double kTimeout = 0.3;  // vsr-drive's default command timeout (= deadline)
constexpr double kBound = 2 * kTimeout;

class DriveFailsafe : public ::testing::Test {
 protected:
  void SetUp() override {
    drive_ = std::make_unique<Process>("vsr-drive", VSR_DRIVE_EXE, std::vector<std::string>{});
    ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.base.stopped; }, 10.0))
        << "vsr-drive did not publish its state";
  }
  std::unique_ptr<Process> commander(const std::vector<std::string>& args) {
    std::vector<std::string> a{"drive"};
    a.insert(a.end(), args.begin(), args.end());
    return std::make_unique<Process>("vsr-dds", VSR_DDS_EXE, a);
  }
  bool moving(double timeout = 10.0) {
    return observer_.waitFor([](const DriveReport& r) { return !r.base.stopped && r.base.v > 0.0; },
                             timeout);
  }
  // The base stays stopped and does not move (odometer constant) for \p seconds.
  void staysStill(double seconds) {
    ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.base.v == 0.0; }, 3.0));
    const double odo = observer_.poll().base.odometer;
    const auto start = Clock::now();
    while (since(start) < seconds) {
      const DriveReport& r = observer_.poll();
      ASSERT_TRUE(r.base.stopped) << "moved again without fresh commands";
      ASSERT_EQ(r.base.odometer, odo);
      sleepFor(0.01);
    }
  }

  transport::Participant participant_{domainOptions()};
  DriveObserver observer_{participant_};
  std::unique_ptr<Process> drive_;
};

TEST_F(DriveFailsafe, Kill9OfTheCommanderStopsTheBaseWithinTwiceTheDeadline) {
  auto cmd = commander({"0.06", "0"});
  ASSERT_TRUE(moving());
  sleepFor(0.5);
  const double killed = transport::realtimeNow();
  cmd->kill9();
  ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.base.stopped; }, 5.0));
  const double fromKill = observer_.stoppedAt() - killed;
  const double fromLast = observer_.stoppedAt() - observer_.lastAccepted();
  const std::string why = observer_.poll().base.stopReason;
  std::printf("kill -9: base stopped %.3f s after the kill, %.3f s after the last command (%s)\n",
              fromKill, fromLast, why.c_str());
  RecordProperty("stop_after_kill_s", std::to_string(fromKill));
  EXPECT_LE(fromKill, kBound);
  EXPECT_LE(fromLast, kBound);
  EXPECT_TRUE(silenceStop(why)) << why;
  staysStill(1.0);
  // Fresh commands from a new commander move it again.
  auto again = commander({"0.05", "0", "--for", "1.5"});
  EXPECT_TRUE(moving());
  EXPECT_EQ(again->wait(10.0), 0);
}

TEST_F(DriveFailsafe, DeletingTheCommandersWriterStopsTheBase) {
  auto cmd = commander({"0.06", "0", "--for", "1.0", "--linger", "4"});
  ASSERT_TRUE(moving());
  ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.base.stopped; }, 5.0));
  const double fromLast = observer_.stoppedAt() - observer_.lastAccepted();
  const std::string why = observer_.poll().base.stopReason;
  std::printf("writer deleted: base stopped %.3f s after the last command (%s)\n", fromLast,
              why.c_str());
  EXPECT_LE(fromLast, kBound);
  // Normally the writer's disappearance (the matched count drops) is seen within milliseconds;
  // on a loaded machine the watchdog may come first. Either is within the bound.
  EXPECT_TRUE(why.find("commander gone") != std::string::npos || silenceStop(why)) << why;
  EXPECT_TRUE(cmd->running());  // the participant is still there
  EXPECT_TRUE(eventually(
      [&] { return cmd->stdoutText().find("writer deleted") != std::string::npos; }, 3.0));
  staysStill(1.0);
}

TEST_F(DriveFailsafe, CommandsThatJustStopStopTheBase) {
  auto cmd = commander({"0.06", "0", "--for", "1.0", "--idle", "4"});
  ASSERT_TRUE(moving());
  ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.base.stopped; }, 5.0));
  const double fromLast = observer_.stoppedAt() - observer_.lastAccepted();
  const std::string why = observer_.poll().base.stopReason;
  std::printf("commands stopped: base stopped %.3f s after the last command (%s)\n", fromLast,
              why.c_str());
  EXPECT_LE(fromLast, kBound);
  EXPECT_GE(fromLast, 0.8 * kTimeout);  // not before the timeout
  EXPECT_TRUE(silenceStop(why)) << why;
  EXPECT_TRUE(cmd->running());
  staysStill(1.0);
}

TEST_F(DriveFailsafe, OutOfRangeCommandsAreRejectedAndNeverApplied) {
  auto fast = commander({"0.5", "0", "--for", "0.5"});
  EXPECT_EQ(fast->wait(10.0), 0);
  ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.rejected >= 1; }, 5.0));
  const DriveReport r = observer_.poll();
  EXPECT_TRUE(r.base.stopped);
  EXPECT_NE(r.lastRejection.find("linear.x = 0.5 m/s exceeds max_speed 0.09 m/s"),
            std::string::npos)
      << r.lastRejection;
  EXPECT_EQ(r.accepted, 0U);
  EXPECT_EQ(observer_.maxCommandedV(), 0.0);
  EXPECT_EQ(r.base.odometer, 0.0);
  EXPECT_NE(drive_->stderrText().find("rejected command on rt/" + ns() + "/cmd_vel"),
            std::string::npos);
}

TEST_F(DriveFailsafe, DuplicateAndLateMessagesAreDroppedNotApplied) {
  transport::Topic<transport::TwistMsg> topic(
      participant_, transport::topicName(ns(), transport::topic::kCmdVel));
  transport::Writer<transport::TwistMsg> writer(participant_, topic,
                                                transport::commandWriterQos(kTimeout));
  ASSERT_TRUE(writer.waitForReaders(1, 10.0));
  transport::TwistMsg t{};
  t.linear.x = 0.04;
  const dds_time_t stamp = dds_time();
  writer.writeAt(t, stamp);
  ASSERT_TRUE(observer_.waitFor([](const DriveReport& r) { return r.accepted == 1; }, 5.0));
  // Keep-last 1 on both sides: one sample at a time, or a newer one replaces an older in flight.
  const dds_time_t bad[3] = {stamp, stamp - DDS_MSECS(20), dds_time() - DDS_SECS(2)};  // duplicate,
  for (std::uint32_t k = 0; k < 3; ++k) {  // out of order, late
    writer.writeAt(t, bad[k]);
    ASSERT_TRUE(observer_.waitFor([k](const DriveReport& r) { return r.dropped >= k + 1; }, 5.0))
        << "sample " << k << ": dropped " << observer_.poll().dropped;
  }
  DriveReport r = observer_.poll();
  EXPECT_EQ(r.accepted, 1U);
  EXPECT_EQ(r.dropped, 3U);
  // None of them refreshed the watchdog: the base stops on time after the one real command.
  ASSERT_TRUE(observer_.waitFor([](const DriveReport& d) { return d.base.stopped; }, 5.0));
  EXPECT_LE(observer_.stoppedAt() - observer_.lastAccepted(), kBound);
  EXPECT_GE(observer_.stoppedAt() - observer_.lastAccepted(), 0.8 * kTimeout);
  EXPECT_NE(drive_->stderrText().find("dropped duplicate or out-of-order sample"),
            std::string::npos);
  EXPECT_NE(drive_->stderrText().find("dropped late sample"), std::string::npos);
}

}  // namespace
}  // namespace vsr::ddstest
