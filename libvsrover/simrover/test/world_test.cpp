// SPDX-License-Identifier: GPL-2.0-or-later
// The world served over DDS, in this process on the loopback domain (vsr-world runs the same
// class): its options, what it publishes where when free-running, and lockstep without a
// controller (one frame period per timeout, the truth numbering the frames rendered before it).
#include "vsrover/simrover/world.h"

#include <chrono>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "test_domain.h"

#include "vsrover/core/error.h"
#include "vsrover/sim/scenario.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/servo_messages.h"
#include "vsrover/transport/topics.h"
#include "vsrover_test/short_scenario.h"

namespace vsr::simrover {
namespace {

namespace tr = vsr::transport;
using Clock = std::chrono::steady_clock;

// The wall-clock bound of a run that should end much sooner (a minute).
Clock::time_point deadline() {
  return Clock::now() + std::chrono::minutes(1);
}

sim::Scenario shortScenario() {
  return sim::parseScenario(test::shortScenarioYaml(), "short.yaml");
}

// The message of what \p o.validate() throws ("" when it accepts).
std::string refusal(const WorldOptions& o) {
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST(WorldOptions, RefusesWhatItCannotServeNamingTheField) {
  EXPECT_EQ(refusal(WorldOptions{}), "");
  WorldOptions o;
  o.rate = 0.5;
  EXPECT_NE(refusal(o).find("rate = 0.5"), std::string::npos) << refusal(o);
  o = {};
  o.cameraRate = 0.0;
  EXPECT_NE(refusal(o).find("camera_rate = 0"), std::string::npos) << refusal(o);
  o = {};
  o.timeScale = 200.0;
  EXPECT_NE(refusal(o).find("time_scale = 200"), std::string::npos) << refusal(o);
  o = {};
  o.lockstep = true;
  EXPECT_EQ(refusal(o), "");
  o.cameras = false;
  EXPECT_NE(refusal(o).find("lockstep needs the cameras"), std::string::npos) << refusal(o);
  o = {};
  o.lockstep = true;
  o.lockstepOptions.timeout = 0.0;
  EXPECT_NE(refusal(o).find("timeout"), std::string::npos) << refusal(o);
  o = {};
  o.publicNs = "two words";
  EXPECT_NE(refusal(o), "");
}

// The world's publications, read in the test's own participant.
class WorldTest : public ::testing::Test {
 protected:
  WorldTest()
      : participant_(tr::test::testDomainOptions()),
        clockTopic_(participant_, tr::topicName(publicNs_, tr::topic::kClock)),
        imuTopic_(participant_, tr::topicName(publicNs_, tr::topic::kImu)),
        truthTopic_(participant_, tr::topicName(worldNs_, tr::topic::kTruth)),
        clock_(participant_, clockTopic_, tr::sensorQos()),
        imu_(participant_, imuTopic_, tr::sensorQos()),
        truth_(participant_, truthTopic_, tr::stateQos()) {}

  WorldOptions options() const {
    WorldOptions o;
    o.ns = worldNs_;
    o.publicNs = publicNs_;
    return o;
  }
  // Takes what arrived; checks every truth against the clock samples and the world.
  void poll() {
    clock_.take([&](const tr::ClockMsg& m, const tr::SampleMeta&) {
      clockTime = tr::toSeconds(m.clock);
      ++clocks;
    });
    imu_.take([&](const tr::ImuMsg& m, const tr::SampleMeta&) {
      imuTime = tr::toSeconds(m.header.stamp);
      ++imus;
    });
    truth_.take([&](const tr::SimTruthMsg& m, const tr::SampleMeta&) {
      truth = tr::fromMessage(m);
      ++truths;
      onTruth();
    });
  }
  virtual void onTruth() {}

  const std::string publicNs_ = tr::test::testNamespace();
  const std::string worldNs_ = tr::test::testNamespace() + "/sim";
  tr::Participant participant_;
  tr::Topic<tr::ClockMsg> clockTopic_;
  tr::Topic<tr::ImuMsg> imuTopic_;
  tr::Topic<tr::SimTruthMsg> truthTopic_;
  tr::Reader<tr::ClockMsg> clock_;
  tr::Reader<tr::ImuMsg> imu_;
  tr::Reader<tr::SimTruthMsg> truth_;
  double clockTime = -1.0;
  double imuTime = -1.0;
  tr::SimTruth truth;
  int clocks = 0, imus = 0, truths = 0;
};

TEST_F(WorldTest, FreeRunningPublishesClockImuAndTruthInTheirNamespaces) {
  WorldOptions o = options();
  o.cameras = false;
  o.timeScale = 5.0;
  World world(participant_, shortScenario(), o);
  const auto end = deadline();
  world.run([&] {
    poll();
    return (clockTime >= 1.0 && truths > 0 && imus > 0) || Clock::now() > end;
  });
  ASSERT_GE(clockTime, 1.0) << "no simulated second within 60 s of wall clock";
  ASSERT_GT(truths, 0);
  ASSERT_GT(imus, 0);
  // Steps of 1/50 s at 5 times the wall clock: many clock samples, the truth every 0.1 s.
  EXPECT_GT(clocks, truths);
  // Stamps travel as integer nanoseconds: compare within a microsecond.
  EXPECT_LE(truth.time, world.simulator().time() + 1e-6);
  // The imu samples the chassis with the truth (both on the simulated clock).
  EXPECT_GT(imuTime, 0.0);
  EXPECT_LE(imuTime, world.simulator().time() + 1e-6);
  EXPECT_EQ(truth.frame, 0U);  // no cameras
  EXPECT_EQ(world.frames(), 0U);
  EXPECT_EQ(truth.v, 0.0);  // nobody commanded the base
  EXPECT_GT(truth.range, 5.0);
}

// Lockstep: every truth at simulated time k / camera_rate numbers the k frames rendered before.
class LockstepWorldTest : public WorldTest {
 protected:
  void onTruth() override {
    const double k = truth.time * 10.0;
    EXPECT_NEAR(k, std::round(k), 1e-6) << "a truth between frame instants: " << truth.time;
    EXPECT_EQ(truth.frame, static_cast<std::uint64_t>(std::lround(k))) << truth.time;
  }
};

TEST_F(LockstepWorldTest, WithoutAControllerItAdvancesOneFramePeriodPerTimeout) {
  WorldOptions o = options();
  o.lockstep = true;
  o.lockstepOptions.timeout = 0.02;
  World world(participant_, shortScenario(), o);
  const auto end = deadline();
  world.run([&] {
    poll();
    return world.simulator().time() >= 0.5 - 1e-9 || Clock::now() > end;
  });
  ASSERT_NEAR(world.simulator().time(), 0.5, 1e-9) << "not 5 frame periods within 60 s";
  // The first frame and one per advance.
  EXPECT_EQ(world.frames(), 6U);
  EXPECT_GT(truths, 0);
  EXPECT_GT(clocks, 0);
  const double k = clockTime * 10.0;
  EXPECT_NEAR(k, std::round(k), 1e-6) << "the clock between frame instants: " << clockTime;
}

}  // namespace
}  // namespace vsr::simrover
