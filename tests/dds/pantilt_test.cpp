// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-pantilt across processes: the head holds position when the commanding process's rate
// commands stop (it exits), out-of-limit commands are refused, and a restarted pan-tilt process
// (kill -9, start again) is picked up by the client, which re-sends its position command.
#include <cmath>

#include <gtest/gtest.h>

#include "harness.h"

#include "vsrover/transport/head.h"

namespace vsr::ddstest {
namespace {

using transport::HeadMode;

class PanTiltProcess : public ::testing::Test {
 protected:
  std::unique_ptr<Process> startHead() {
    return std::make_unique<Process>("vsr-pantilt", VSR_PANTILT_EXE, std::vector<std::string>{});
  }
  bool at(double pan, double tilt, double timeout = 5.0) {
    return eventually(
        [&] {
          const robot::HeadState s = client_.state();
          return std::abs(s.pan - pan) < 1e-6 && std::abs(s.tilt - tilt) < 1e-6;
        },
        timeout);
  }
  transport::Participant participant_{domainOptions()};
  transport::DdsPanTilt client_{participant_, transport::DdsPanTiltOptions{ns(), 0.3}};
};

TEST_F(PanTiltProcess, HoldsPositionWhenTheRateCommanderStops) {
  auto head = startHead();
  ASSERT_TRUE(client_.waitForServer(10.0));
  auto cmd = std::make_unique<Process>(
      "vsr-dds", VSR_DDS_EXE,
      std::vector<std::string>{"head", "--pan-rate", "0.4", "--for", "0.6"});
  ASSERT_TRUE(eventually([&] { return client_.state().pan > 0.05; }, 10.0));
  EXPECT_EQ(cmd->wait(10.0), 0);
  ASSERT_TRUE(eventually(
      [&] {
        auto s = client_.status();
        return s && s->mode == HeadMode::kHold;
      },
      3.0));
  sleepFor(0.15);
  const double held = client_.state().pan;
  sleepFor(0.5);
  EXPECT_NEAR(client_.state().pan, held, 1e-9);
  EXPECT_LT(held, 0.4 * (0.6 + 2 * 0.3) + 0.05);  // it did not run on
}

TEST_F(PanTiltProcess, RefusesOutOfLimitCommands) {
  auto head = startHead();
  ASSERT_TRUE(client_.waitForServer(10.0));
  const robot::HeadLimits l = client_.limits();
  client_.commandAngles(0.0, l.tiltMax + 0.1);
  ASSERT_TRUE(eventually(
      [&] {
        auto s = client_.status();
        return s && s->rejected == 1;
      },
      5.0));
  EXPECT_NE(client_.status()->lastRejection.find("tilt angle"), std::string::npos);
  EXPECT_NEAR(client_.state().tilt, 0.0, 1e-12);
  EXPECT_NE(head->stderrText().find("rejected command on rt/" + ns() + "/head/command"),
            std::string::npos);
}

TEST_F(PanTiltProcess, ARestartedHeadProcessIsPickedUpAndGetsThePositionAgain) {
  auto head = startHead();
  ASSERT_TRUE(client_.waitForServer(10.0));
  client_.commandAngles(0.5, 0.1);
  ASSERT_TRUE(at(0.5, 0.1));
  const double before = client_.state().time;
  head->kill9();
  head = startHead();  // a new process: its kinematic head starts at (0, 0)
  ASSERT_TRUE(eventually([&] { return client_.state().time > before + 0.2; }, 10.0))
      << "no state from the restarted head";
  // The client re-sent its position command when the new server matched: no new command here.
  EXPECT_TRUE(at(0.5, 0.1)) << client_.state().pan << " " << client_.state().tilt;
  // And it takes commands again.
  client_.commandAngles(-0.2, 0.0);
  EXPECT_TRUE(at(-0.2, 0.0));
}

}  // namespace
}  // namespace vsr::ddstest
