// SPDX-License-Identifier: GPL-2.0-or-later
// DriveServer against DdsDriveBase and raw writers, in one process over the loopback domain:
// limits, rejection, duplicates, late and stale samples, the watchdog, writer loss.
// (tests/dds runs the same behaviour across processes, with kill -9.)
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/devices/kinematic_drive.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {
namespace {

using devices::KinematicDriveBase;
using test::eventually;
using test::secondsSince;
using test::testDomainOptions;
using test::testNamespace;

// When commands stop, the watchdog, the missed deadline and the writer's lapsed liveliness
// (manual-by-topic, lease = deadline) all fire at about the same time; any one stops the base.
bool stoppedForSilence(const std::string& why) {
  return why.find("watchdog") != std::string::npos || why.find("deadline") != std::string::npos ||
         why.find("liveliness") != std::string::npos;
}

// A kinematic base that remembers the largest command it was ever given.
class RecordingBase : public robot::DriveBase {
 public:
  void command(double v, double w) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    maxV_ = std::max(maxV_, std::abs(v));
    maxW_ = std::max(maxW_, std::abs(w));
    ++commands_;
    base_.command(v, w);
  }
  void stop() override {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++stops_;
    base_.stop();
  }
  [[nodiscard]] robot::BaseState state() const override {
    const std::lock_guard<std::mutex> lock(mutex_);
    return base_.state();
  }
  double maxV() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return maxV_;
  }
  int commands() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }

 private:
  mutable std::mutex mutex_;
  KinematicDriveBase base_;
  double maxV_ = 0.0;
  double maxW_ = 0.0;
  int commands_ = 0;
  int stops_ = 0;
};

class DriveServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<DriveServer>(serverSide_, base_, options_, testNamespace(),
                                            events_.handler());
    runner_ = std::make_unique<test::Runner>(
        serverSide_, [this](WaitSet& ws) { server_->attach(ws); },
        [this] { return server_->process(); });
    client_ =
        std::make_unique<DdsDriveBase>(clientSide_, DdsDriveBaseOptions{testNamespace(), 0.3});
    ASSERT_TRUE(client_->waitForServer(5.0));
  }
  void TearDown() override {
    client_.reset();
    runner_.reset();
  }
  DriveReport report() const { return client_->report().value_or(DriveReport{}); }
  // Commands at 20 Hz for \p seconds.
  void drive(double v, double w, double seconds) {
    const auto start = std::chrono::steady_clock::now();
    while (secondsSince(start) < seconds) {
      client_->command(v, w);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  // A raw writer on the same topic (what a foreign commander would use).
  std::unique_ptr<Writer<TwistMsg>> rawWriter() {
    rawTopic_ =
        std::make_unique<Topic<TwistMsg>>(clientSide_, topicName(testNamespace(), topic::kCmdVel));
    auto w = std::make_unique<Writer<TwistMsg>>(clientSide_, *rawTopic_, commandWriterQos(0.3));
    EXPECT_TRUE(w->waitForReaders(1, 5.0));
    return w;
  }
  bool waitFor(const std::function<bool(const DriveReport&)>& pred, double timeout = 3.0) {
    return eventually([&] { return pred(report()); }, timeout);
  }

  Participant serverSide_{testDomainOptions()};
  Participant clientSide_{testDomainOptions()};
  DriveServerOptions options_;
  RecordingBase base_;
  test::Events events_;
  std::unique_ptr<DriveServer> server_;
  std::unique_ptr<test::Runner> runner_;
  std::unique_ptr<DdsDriveBase> client_;
  std::unique_ptr<Topic<TwistMsg>> rawTopic_;
};

TEST_F(DriveServerTest, StartsStoppedThenFollowsCommands) {
  const DriveReport start = report();
  EXPECT_TRUE(start.base.stopped);
  EXPECT_EQ(start.base.stopReason, "no command yet");
  EXPECT_DOUBLE_EQ(start.maxSpeed, 0.09);
  EXPECT_DOUBLE_EQ(start.commandTimeout, 0.3);
  drive(0.05, 0.1, 0.6);
  const DriveReport r = report();
  EXPECT_FALSE(r.base.stopped) << r.base.stopReason;
  EXPECT_DOUBLE_EQ(r.commandedV, 0.05);
  EXPECT_DOUBLE_EQ(r.commandedW, 0.1);
  EXPECT_GT(r.base.v, 0.0);
  EXPECT_GT(r.base.odometer, 0.0);
  EXPECT_GE(r.accepted, 8U);
  EXPECT_EQ(r.rejected, 0U);
  EXPECT_GT(r.commandLatency, 0.0);
  EXPECT_LT(r.commandLatency, 0.3);
  client_->stop();
  EXPECT_TRUE(waitFor([](const DriveReport& d) { return d.base.stopped; }));
  EXPECT_EQ(report().base.stopReason, "zero command");
}

TEST_F(DriveServerTest, OutOfRangeCommandsAreRejectedNeverAppliedAndStopTheBase) {
  drive(0.05, 0.0, 0.3);
  client_->command(0.5, 0.0);
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.rejected >= 1; }));
  const DriveReport r = report();
  EXPECT_TRUE(r.base.stopped);
  EXPECT_NE(r.base.stopReason.find("rejected command"), std::string::npos) << r.base.stopReason;
  EXPECT_NE(r.lastRejection.find("linear.x = 0.5 m/s exceeds max_speed 0.09"), std::string::npos)
      << r.lastRejection;
  EXPECT_LE(base_.maxV(), 0.05 + 1e-12);  // the backend never saw 0.5
  EXPECT_TRUE(events_.contains("rejected command on rt/" + testNamespace() + "/cmd_vel"));

  client_->command(0.0, 1.0);  // turn rate above 0.25 rad/s
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.rejected >= 2; }));
  EXPECT_NE(report().lastRejection.find("angular.z = 1 rad/s exceeds max_turn_rate"),
            std::string::npos);
  client_->command(std::nan(""), 0.0);
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.rejected >= 3; }));
  EXPECT_NE(report().lastRejection.find("not finite"), std::string::npos);

  auto raw = rawWriter();
  TwistMsg lateral{};
  lateral.linear.y = 0.02;
  raw->write(lateral);
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.rejected >= 4; }));
  EXPECT_NE(report().lastRejection.find("linear.y = 0.02: a skid-steer base"), std::string::npos);
  EXPECT_TRUE(report().base.stopped);
  EXPECT_LE(base_.maxV(), 0.05 + 1e-12);
}

TEST_F(DriveServerTest, DuplicateLateAndStaleSamplesAreDroppedAndCounted) {
  auto raw = rawWriter();
  TwistMsg t{};
  t.linear.x = 0.04;
  const dds_time_t stamp = dds_time();
  raw->writeAt(t, stamp);
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.accepted == 1; }));
  EXPECT_FALSE(report().base.stopped);
  raw->writeAt(t, stamp);  // the same sample again
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.dropped == 1; }));
  EXPECT_EQ(report().accepted, 1U);
  EXPECT_NE(report().lastRejection.find("duplicate"), std::string::npos) << report().lastRejection;

  raw->writeAt(t, dds_time() - DDS_SECS(1));  // a second old: late
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.dropped == 2; }));
  EXPECT_NE(report().lastRejection.find("late sample"), std::string::npos)
      << report().lastRejection;
  EXPECT_EQ(report().accepted, 1U);

  // The watchdog stops the base (no refresh came: duplicates and late samples do not count).
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.base.stopped; }, 2.0));
  EXPECT_TRUE(stoppedForSilence(report().base.stopReason)) << report().base.stopReason;
  // A sample written before the stop but arriving after it does not restart the base.
  raw->writeAt(t, dds_time() - DDS_MSECS(150));
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.dropped == 3; }));
  EXPECT_NE(report().lastRejection.find("before the stop"), std::string::npos)
      << report().lastRejection;
  EXPECT_TRUE(report().base.stopped);
  // A fresh one does.
  raw->write(t);
  EXPECT_TRUE(waitFor([](const DriveReport& d) { return !d.base.stopped; }));
}

TEST_F(DriveServerTest, WatchdogStopsWhenCommandsStopAndTheBaseWaitsForFreshOnes) {
  drive(0.06, 0.0, 0.5);
  const auto last = std::chrono::steady_clock::now();
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.base.stopped; }, 2.0));
  const double latency = secondsSince(last);
  const DriveReport r = report();
  EXPECT_TRUE(stoppedForSilence(r.base.stopReason)) << r.base.stopReason;
  EXPECT_GE(latency, 0.25);  // not before the timeout (0.3 s after the last command)
  EXPECT_LE(latency, 2 * 0.3 + 0.2);
  // Stays stopped: no command, no motion.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the base decelerates fully
  const double odo = report().base.odometer;
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_TRUE(report().base.stopped);
  EXPECT_DOUBLE_EQ(report().base.odometer, odo);
  EXPECT_DOUBLE_EQ(report().base.v, 0.0);
  drive(0.06, 0.0, 0.3);
  EXPECT_FALSE(report().base.stopped);
}

TEST_F(DriveServerTest, DeletingTheCommandWriterStopsTheBase) {
  drive(0.06, 0.0, 0.5);
  ASSERT_FALSE(report().base.stopped);
  // The commanding participant stays; only its writer goes.
  auto other =
      std::make_unique<DdsDriveBase>(clientSide_, DdsDriveBaseOptions{testNamespace(), 0.3});
  ASSERT_TRUE(other->waitForServer(5.0));
  for (int i = 0; i < 6; ++i) {
    other->command(0.07, 0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.commandedV == 0.07; }));
  const auto gone = std::chrono::steady_clock::now();
  other.reset();
  ASSERT_TRUE(waitFor([](const DriveReport& d) { return d.base.stopped; }, 2.0));
  const double latency = secondsSince(gone);
  EXPECT_LE(latency, 2 * 0.3);
  EXPECT_NE(report().base.stopReason.find("commander"), std::string::npos)
      << report().base.stopReason;
}

TEST(DriveServerQos, RequiringTheDeadlineRefusesWritersWithoutOneAndSaysWhy) {
  Participant p(testDomainOptions());
  KinematicDriveBase base;
  test::Events events;
  DriveServer server(p, base, DriveServerOptions{}, testNamespace(), events.handler());
  test::Runner runner(
      p, [&](WaitSet& ws) { server.attach(ws); }, [&] { return server.process(); });
  Topic<TwistMsg> topic(p, topicName(testNamespace(), topic::kCmdVel));
  Writer<TwistMsg> rosDefault(p, topic, QosProfile{});  // reliable, no deadline
  EXPECT_FALSE(rosDefault.waitForReaders(1, 1.0));
  EXPECT_TRUE(eventually([&] { return events.contains("incompatible QoS (DEADLINE)"); }, 2.0))
      << events.all();
}

TEST(DriveServerQos, WithoutTheDeadlineRequirementAnyReliableWriterDrives) {
  Participant p(testDomainOptions());
  KinematicDriveBase base;
  DriveServerOptions o;
  o.requireDeadline = false;
  DriveServer server(p, base, o, testNamespace());
  test::Runner runner(
      p, [&](WaitSet& ws) { server.attach(ws); }, [&] { return server.process(); });
  Topic<TwistMsg> topic(p, topicName(testNamespace(), topic::kCmdVel));
  QosProfile rosDefault;
  rosDefault.depth = 10;
  Writer<TwistMsg> writer(p, topic, rosDefault);
  ASSERT_TRUE(writer.waitForReaders(1, 5.0));
  DdsDriveBase observer(p, DdsDriveBaseOptions{testNamespace(), 0.3});
  TwistMsg t{};
  t.linear.x = 0.03;
  writer.write(t);
  EXPECT_TRUE(eventually(
      [&] {
        auto r = observer.report();
        return r && r->commandedV == 0.03;
      },
      3.0));
}

TEST(DriveOptions, ValidateReadAndRuntimeRules) {
  DriveServerOptions o;
  o.maxSpeed = -1;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = {};
  config::Node ok = config::parse("max_speed: 0.05\nrequire_deadline: false\n");
  readDriveOptions(ok, o);
  EXPECT_DOUBLE_EQ(o.maxSpeed, 0.05);
  EXPECT_FALSE(o.requireDeadline);
  EXPECT_THROW(readDriveOptions(config::parse("max_sped: 0.05\n"), o), ConfigError);
  EXPECT_THROW(readDriveOptions(config::parse("command_timeout: 0.001\n"), o), InvalidArgument);
  DriveServerOptions run;
  EXPECT_THROW(readDriveRuntimeParameters(config::parse("command_timeout: 0.5\n"), run),
               ConfigError);
  readDriveRuntimeParameters(config::parse("max_turn_rate: 0.1\n"), run);
  EXPECT_DOUBLE_EQ(run.maxTurnRate, 0.1);
  DriveServerOptions back;
  readDriveOptions(config::parse(toYaml(run)), back);
  EXPECT_DOUBLE_EQ(back.maxTurnRate, 0.1);
  EXPECT_EQ(toYaml(back), toYaml(run));
}

TEST(DriveOptions, CheckTwist) {
  DriveServerOptions o;
  TwistMsg t{};
  EXPECT_EQ(checkTwist(t, o), "");
  t.linear.x = 0.09;
  t.angular.z = -0.25;
  EXPECT_EQ(checkTwist(t, o), "");
  t.linear.x = -0.0901;
  EXPECT_NE(checkTwist(t, o).find("exceeds max_speed"), std::string::npos);
  t.linear.x = 0.0;
  t.angular.x = 0.01;
  EXPECT_NE(checkTwist(t, o).find("angular.x"), std::string::npos);
  t.angular.x = std::numeric_limits<double>::infinity();
  EXPECT_NE(checkTwist(t, o).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace vsr::transport
