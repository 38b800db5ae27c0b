// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-drive and vsr-pantilt as processes never exit on a parameter message: each hostile set
// (a key that is not a name, deep nesting, a megabyte string, binary bytes, an alias without
// anchor, ...) sent the way `vsr-dds param` sends it is answered with a refusal that says what
// was wrong; afterwards the process still takes a valid set and still obeys its commands.
#include <cmath>

#include <gtest/gtest.h>

#include "harness.h"

#include "vsrover/transport/head.h"
#include "vsrover/transport/parameters.h"
#include "vsrover_test/hostile_yaml.h"

namespace vsr::ddstest {
namespace {

using transport::DriveReport;

// Sends every hostile text through \p client and checks each answer is a refusal with a reason,
// the parameters in force unchanged and \p process still running.
void refusesEveryHostileSet(transport::ParameterClient& client, Process& process) {
  const auto start = client.latest(10.0);
  ASSERT_TRUE(start) << "no start-up answer";
  for (const test::HostileText& h : test::hostileParameterTexts()) {
    SCOPED_TRACE(h.name);
    const auto a = client.set(h.text, 10.0);
    ASSERT_TRUE(a) << "no answer to the " << h.name;
    EXPECT_FALSE(a->accepted);
    EXPECT_FALSE(a->message.empty());
    EXPECT_LT(a->message.size(), 1000U) << a->message.substr(0, 300);
    EXPECT_EQ(a->message.find("bad conversion"), std::string::npos) << a->message;
    EXPECT_EQ(a->effectiveYaml, start->effectiveYaml);
    ASSERT_TRUE(process.running()) << "the process exited on the " << h.name;
  }
  const auto key = client.set("{[a, b]: 1}", 10.0);
  ASSERT_TRUE(key);
  EXPECT_FALSE(key->accepted);
  EXPECT_NE(key->message.find("a key that is not a name (a list at line 1, column 2)"),
            std::string::npos)
      << key->message;
}

TEST(ParametersProcess, VsrDriveRefusesHostileSetsThenTakesAValidOneAndStillDrives) {
  transport::Participant participant{domainOptions()};
  DriveObserver observer{participant};
  Process drive("vsr-drive", VSR_DRIVE_EXE, {"--backend", "kinematic"});
  ASSERT_TRUE(observer.waitFor([](const DriveReport& r) { return r.base.stopped; }, 10.0))
      << "vsr-drive did not publish its state";
  transport::ParameterClient client(participant, ns(), "drive");
  refusesEveryHostileSet(client, drive);

  const auto good = client.set("max_speed: 0.05\n", 10.0);
  ASSERT_TRUE(good);
  EXPECT_TRUE(good->accepted) << good->message;
  EXPECT_NE(good->effectiveYaml.find("max_speed: 0.05"), std::string::npos) << good->effectiveYaml;

  // The new limit is in force (0.07 m/s is now refused) and the base obeys a command within it.
  const std::uint32_t rejectedBefore = observer.poll().rejected;
  Process fast("vsr-dds", VSR_DDS_EXE, {"drive", "0.07", "0", "--for", "0.5"});
  EXPECT_TRUE(
      observer.waitFor([&](const DriveReport& r) { return r.rejected > rejectedBefore; }, 10.0));
  EXPECT_EQ(fast.wait(10.0), 0);
  Process cmd("vsr-dds", VSR_DDS_EXE, {"drive", "0.04", "0", "--for", "1.5"});
  EXPECT_TRUE(observer.waitFor(
      [](const DriveReport& r) { return !r.base.stopped && r.base.v > 0.0; }, 10.0))
      << "the base did not move on a valid command";
  EXPECT_LE(observer.maxCommandedV(), 0.05 + 1e-9);
  EXPECT_EQ(cmd.wait(10.0), 0);
  EXPECT_TRUE(drive.running());
  EXPECT_NE(drive.stderrText().find("refused on rt/" + ns() + "/vsrover/drive/parameters"),
            std::string::npos);
}

TEST(ParametersProcess, VsrPantiltRefusesHostileSetsThenTakesAValidOneAndStillMoves) {
  transport::Participant participant{domainOptions()};
  transport::DdsPanTilt head{participant, transport::DdsPanTiltOptions{ns(), 0.3}};
  Process pantilt("vsr-pantilt", VSR_PANTILT_EXE, {"--backend", "kinematic"});
  ASSERT_TRUE(head.waitForServer(10.0));
  transport::ParameterClient client(participant, ns(), "pantilt");
  refusesEveryHostileSet(client, pantilt);

  const auto good = client.set("status_period: 0.2\n", 10.0);
  ASSERT_TRUE(good);
  EXPECT_TRUE(good->accepted) << good->message;
  EXPECT_NE(good->effectiveYaml.find("status_period: 0.2"), std::string::npos)
      << good->effectiveYaml;

  head.commandAngles(0.3, 0.1);
  EXPECT_TRUE(eventually(
      [&] {
        const robot::HeadState s = head.state();
        return std::abs(s.pan - 0.3) < 1e-6 && std::abs(s.tilt - 0.1) < 1e-6;
      },
      10.0))
      << "the head did not move on a valid command";
  EXPECT_TRUE(pantilt.running());
}

}  // namespace
}  // namespace vsr::ddstest
