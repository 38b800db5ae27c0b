// SPDX-License-Identifier: GPL-2.0-or-later
// A device process told to serve vsr-world's device (`--backend world`) when no vsr-world runs:
// it waits --world-timeout for the world's server, then exits with status 1 and says so. It
// never serves its own topics meanwhile: no command reader appears that could take commands the
// process cannot carry out.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "harness.h"

#include "vsrover/transport/camera.h"
#include "vsrover/transport/head.h"

namespace vsr::ddstest {
namespace {

constexpr double kWorldTimeout = 1.0;

// Which endpoint of its own the program would have on the served topic.
enum class Served { kCommands, kImages };

// Starts \p program with the world backend in a namespace no world serves, checks that nothing
// of its own appears on \p topicName (its command reader, or the camera's image writer) and that
// it exits with status 1 naming the missing \p device.
template <class Msg>
void refusesToServeWithoutItsWorld(const std::string& name, const char* program,
                                   std::string_view topicName, Served served, const char* device) {
  const std::string worldNs = ns() + "/noworld";
  transport::Participant p(domainOptions());
  transport::Topic<Msg> topic(p, transport::topicName(ns(), topicName));
  // A commander sees the program's command reader; a best-effort listener any image writer.
  std::optional<transport::Writer<Msg>> commander;
  std::optional<transport::Reader<Msg>> listener;
  if (served == Served::kCommands) {
    commander.emplace(p, topic, transport::commandWriterQos(0.3));
  } else {
    listener.emplace(p, topic, transport::sensorQos());
  }
  auto appeared = [&] {
    return commander ? commander->matched().current : listener->matched().current;
  };
  const auto started = Clock::now();
  Process proc(name, program,
               {"--backend", "world", "--world-namespace", worldNs, "--world-timeout", "1"});
  std::optional<int> rc;
  int seen = 0;
  while (since(started) < 20.0 && !(rc = proc.wait(0.01))) seen = std::max(seen, appeared());
  ASSERT_TRUE(rc.has_value()) << name << " still runs " << since(started) << " s after its start";
  EXPECT_EQ(*rc, 1) << proc.stderrText();
  EXPECT_GE(since(started), 0.9 * kWorldTimeout);  // it did wait for the world
  const std::string expected = std::string(name) + ": no world " + device + " on namespace '" +
                               worldNs + "' within 1 s (is vsr-world running?)";
  EXPECT_NE(proc.stderrText().find(expected), std::string::npos) << proc.stderrText();
  EXPECT_EQ(std::max(seen, appeared()), 0)
      << name << " served " << topic.name() << " without a world";
}

TEST(MissingWorld, DriveExitsWithAnErrorInsteadOfTakingCommands) {
  refusesToServeWithoutItsWorld<transport::TwistMsg>(
      "vsr-drive", VSR_DRIVE_EXE, transport::topic::kCmdVel, Served::kCommands, "drive");
}

TEST(MissingWorld, PanTiltExitsWithAnErrorInsteadOfTakingCommands) {
  refusesToServeWithoutItsWorld<transport::JointStateMsg>(
      "vsr-pantilt", VSR_PANTILT_EXE, transport::topic::kHeadCommand, Served::kCommands, "head");
}

TEST(MissingWorld, CameraExitsWithAnErrorInsteadOfPublishing) {
  refusesToServeWithoutItsWorld<transport::ImageMsg>(
      "vsr-camera", VSR_CAMERA_EXE, transport::topic::kLeftImage, Served::kImages, "camera");
}

TEST(MissingWorld, ATimeoutOutOfRangeIsRefusedAtOnce) {
  Process proc("vsr-drive", VSR_DRIVE_EXE, {"--backend", "world", "--world-timeout", "0"});
  const std::optional<int> rc = proc.wait(10.0);
  ASSERT_TRUE(rc.has_value()) << "vsr-drive still runs with --world-timeout 0";
  EXPECT_EQ(*rc, 1);
  EXPECT_NE(proc.stderrText().find("world backend option timeout = 0 is outside 0.1 .. 3600 s"),
            std::string::npos)
      << proc.stderrText();
}

}  // namespace
}  // namespace vsr::ddstest
