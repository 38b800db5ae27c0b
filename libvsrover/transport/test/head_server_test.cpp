// SPDX-License-Identifier: GPL-2.0-or-later
// PanTiltServer against DdsPanTilt and raw writers, in one process: angles, rates, limits,
// rejection, the rate timeout (the head holds), writer loss.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "runner.h"
#include "test_domain.h"

#include "vsrover/devices/kinematic_pan_tilt.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/topics.h"

namespace vsr::transport {
namespace {

using devices::KinematicPanTilt;
using test::eventually;
using test::secondsSince;
using test::testDomainOptions;
using test::testNamespace;

class HeadServerTest : public ::testing::Test {
 protected:
  void start(const PanTiltServerOptions& options = {}) {
    server_ = std::make_unique<PanTiltServer>(serverSide_, head_, options, testNamespace(),
                                              events_.handler());
    runner_ = std::make_unique<test::Runner>(
        serverSide_, [this](WaitSet& ws) { server_->attach(ws); },
        [this] { return server_->process(); });
    client_ = std::make_unique<DdsPanTilt>(clientSide_, DdsPanTiltOptions{testNamespace(), 0.3});
    ASSERT_TRUE(client_->waitForServer(5.0));
  }
  void TearDown() override {
    client_.reset();
    runner_.reset();
  }
  HeadStatusReport status() const { return client_->status().value_or(HeadStatusReport{}); }
  bool waitStatus(const std::function<bool(const HeadStatusReport&)>& pred, double t = 3.0) {
    return eventually([&] { return pred(status()); }, t);
  }
  bool waitState(const std::function<bool(const robot::HeadState&)>& pred, double t = 3.0) {
    return eventually([&] { return pred(client_->state()); }, t);
  }

  Participant serverSide_{testDomainOptions()};
  Participant clientSide_{testDomainOptions()};
  KinematicPanTilt head_{robot::HeadLimits{-3.0, 3.0, -1.0, 0.5, 2.0}};
  test::Events events_;
  std::unique_ptr<PanTiltServer> server_;
  std::unique_ptr<test::Runner> runner_;
  std::unique_ptr<DdsPanTilt> client_;
};

TEST_F(HeadServerTest, MovesToAnglesAndPublishesLimits) {
  start();
  const robot::HeadLimits l = client_->limits();
  EXPECT_DOUBLE_EQ(l.tiltMax, 0.5);
  EXPECT_DOUBLE_EQ(l.maxRate, 2.0);
  client_->commandAngles(0.4, -0.2);
  ASSERT_TRUE(waitState([](const robot::HeadState& s) {
    return std::abs(s.pan - 0.4) < 1e-9 && std::abs(s.tilt + 0.2) < 1e-9;
  })) << client_->state().pan;
  EXPECT_EQ(status().mode, HeadMode::kPosition);
  EXPECT_GT(client_->state().time, 1e9);  // realtime stamps
}

TEST_F(HeadServerTest, OutOfLimitCommandsAreRejectedAndNeverApplied) {
  start();
  client_->commandAngles(0.2, 0.0);
  ASSERT_TRUE(waitState([](const robot::HeadState& s) { return std::abs(s.pan - 0.2) < 1e-9; }));
  client_->commandAngles(0.1, 0.9);  // tilt above 0.5
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.rejected == 1; }));
  EXPECT_NE(status().lastRejection.find("tilt angle = 0.9 rad is outside -1 .. 0.5"),
            std::string::npos)
      << status().lastRejection;
  client_->commandRates(2.5, 0.0);  // above 2 rad/s
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.rejected == 2; }));
  EXPECT_NE(status().lastRejection.find("exceeds max_rate"), std::string::npos);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_NEAR(client_->state().pan, 0.2, 1e-9);  // neither command moved it
  EXPECT_NEAR(client_->state().tilt, 0.0, 1e-9);

  // Malformed JointStates from a raw writer.
  Topic<JointStateMsg> topic(clientSide_, topicName(testNamespace(), topic::kHeadCommand));
  Writer<JointStateMsg> raw(clientSide_, topic, commandWriterQos(0.3));
  ASSERT_TRUE(raw.waitForReaders(1, 5.0));
  auto sendRaw = [&](const std::vector<std::string>& names, const std::vector<double>& pos,
                     const std::vector<double>& vel) {
    Owned<JointStateMsg> m;
    setSequence(m->name, names);
    setSequence(m->position, pos);
    setSequence(m->velocity, vel);
    raw.write(*m);
  };
  sendRaw({"pan", "roll"}, {0.1, 0.1}, {});
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.rejected == 3; }));
  EXPECT_NE(status().lastRejection.find("unknown joint 'roll'"), std::string::npos);
  sendRaw({"pan"}, {0.1}, {0.1});
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.rejected == 4; }));
  EXPECT_NE(status().lastRejection.find("not both"), std::string::npos);
  sendRaw({"pan", "tilt"}, {0.1}, {});
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.rejected == 5; }));
  EXPECT_NE(status().lastRejection.find("1 values for 2 names"), std::string::npos);
  // One axis only: the other keeps its target.
  sendRaw({"pan"}, {-0.3}, {});
  ASSERT_TRUE(waitState([](const robot::HeadState& s) { return std::abs(s.pan + 0.3) < 1e-9; }));
  EXPECT_NEAR(client_->state().tilt, 0.0, 1e-9);
  EXPECT_EQ(status().accepted, 2U);
}

TEST_F(HeadServerTest, HoldsPositionWhenRateCommandsStop) {
  start();
  const auto start = std::chrono::steady_clock::now();
  while (secondsSince(start) < 0.3) {
    client_->commandRates(0.5, 0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(status().mode, HeadMode::kRate);
  EXPECT_GT(client_->state().pan, 0.05);
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.mode == HeadMode::kHold; }, 2.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // a joint state from after the stop
  const double held = client_->state().pan;
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_NEAR(client_->state().pan, held, 1e-9);
  EXPECT_LT(held, 0.5 * 0.3 + 0.5 * (0.3 + 0.3) + 0.05);  // stopped within the timeout
  // The rate timeout or the writer's lapsed liveliness (lease = deadline) stopped it.
  EXPECT_TRUE(events_.contains("rate commands stopped") || events_.contains("lost liveliness"))
      << events_.all();
}

TEST_F(HeadServerTest, RateMotionStopsAtANarrowedLimit) {
  PanTiltServerOptions o;
  o.panMax = 0.3;
  start(o);
  EXPECT_DOUBLE_EQ(client_->limits().panMax, 0.3);
  const auto t0 = std::chrono::steady_clock::now();
  while (secondsSince(t0) < 0.6) {
    client_->commandRates(1.0, 0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_LE(client_->state().pan, 0.3 + 0.02);
  EXPECT_GE(client_->state().pan, 0.3 - 1e-9);
  client_->commandAngles(0.35, 0.0);  // outside the narrowed range
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.rejected == 1; }));
}

TEST_F(HeadServerTest, LosingTheRateWriterHolds) {
  start();
  auto other = std::make_unique<DdsPanTilt>(clientSide_, DdsPanTiltOptions{testNamespace(), 0.3});
  ASSERT_TRUE(other->waitForServer(5.0));
  other->commandRates(0.2, 0.0);
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.mode == HeadMode::kRate; }));
  const auto gone = std::chrono::steady_clock::now();
  other.reset();
  ASSERT_TRUE(waitStatus([](const HeadStatusReport& r) { return r.mode == HeadMode::kHold; }, 2.0));
  EXPECT_LT(secondsSince(gone), 0.6);
}

TEST(HeadCommands, Parse) {
  const robot::HeadLimits l{-1.0, 1.0, -0.5, 0.5, 2.0};
  std::string why;
  Owned<JointStateMsg> m;
  EXPECT_FALSE(parseHeadCommand(*m, l, why));
  EXPECT_NE(why.find("name is empty"), std::string::npos);
  setSequence(m->name, {"tilt", "pan"});
  const double pos[2] = {0.25, -0.75};
  setSequence(m->position, pos);
  auto c = parseHeadCommand(*m, l, why);
  ASSERT_TRUE(c) << why;
  EXPECT_EQ(c->mode, HeadMode::kPosition);
  EXPECT_DOUBLE_EQ(*c->tilt, 0.25);
  EXPECT_DOUBLE_EQ(*c->pan, -0.75);
  setSequence(m->name, {"pan", "pan"});
  EXPECT_FALSE(parseHeadCommand(*m, l, why));
  EXPECT_NE(why.find("named twice"), std::string::npos);
  setSequence(m->name, {"pan", "tilt"});
  const double nan2[2] = {std::nan(""), 0.0};
  setSequence(m->position, nan2);
  EXPECT_FALSE(parseHeadCommand(*m, l, why));
  EXPECT_NE(why.find("not finite"), std::string::npos);
  setSequence(m->position, std::span<const double>{});
  const double eff[2] = {1.0, 1.0};
  setSequence(m->effort, eff);
  EXPECT_FALSE(parseHeadCommand(*m, l, why));
  EXPECT_NE(why.find("effort"), std::string::npos);
}

TEST(HeadOptions, LimitsAndYaml) {
  PanTiltServerOptions o;
  const robot::HeadLimits hw{-3.0, 3.0, -1.0, 1.0, 3.0};
  o.tiltMin = -0.5;
  EXPECT_DOUBLE_EQ(o.effectiveLimits(hw).tiltMin, -0.5);
  o.tiltMin = -1.5;  // outside the hardware's range
  EXPECT_THROW((void)o.effectiveLimits(hw), InvalidArgument);
  o = {};
  o.maxRate = 4.0;
  EXPECT_THROW((void)o.effectiveLimits(hw), InvalidArgument);
  o = {};
  o.panMin = 1.0;
  o.panMax = 0.5;
  EXPECT_THROW((void)o.effectiveLimits(hw), InvalidArgument);
  PanTiltServerOptions y;
  readPanTiltOptions(config::parse("pan_max: 1.5\nstate_period: 0.02\n"), y);
  EXPECT_DOUBLE_EQ(*y.panMax, 1.5);
  EXPECT_FALSE(y.panMin);
  EXPECT_THROW(readPanTiltOptions(config::parse("pan_maxx: 1\n"), y), ConfigError);
  EXPECT_THROW(readPanTiltRuntimeParameters(config::parse("rate_timeout: 1\n"), y), ConfigError);
  PanTiltServerOptions back;
  readPanTiltOptions(config::parse(toYaml(y)), back);
  EXPECT_EQ(toYaml(back), toYaml(y));
}

}  // namespace
}  // namespace vsr::transport
