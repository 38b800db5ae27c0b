// SPDX-License-Identifier: GPL-2.0-or-later
// The simulated rover across processes: vsr-world owns the simulator; vsr-drive, vsr-pantilt and
// vsr-camera run with `--backend world`; the test is the controller, through DdsDevices (the
// robot/ interfaces a controller uses) with simulated time. One world: driving moves the body
// and the images, the head command moves the head the cameras look from, frames are stamped on
// the simulated clock. Killing vsr-drive stops the simulated base (vsr-world's own watchdog).
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "harness.h"

#include "vsrover/transport/devices.h"
#include "vsrover/transport/servo_messages.h"

namespace vsr::ddstest {
namespace {

class TruthObserver {
 public:
  explicit TruthObserver(const transport::Participant& p, const std::string& worldNs)
      : topic_(p, transport::topicName(worldNs, transport::topic::kTruth)),
        reader_(p, topic_, transport::stateQos()) {}
  const transport::SimTruth& poll() {
    reader_.take([&](const transport::SimTruthMsg& m, const transport::SampleMeta&) {
      latest_ = transport::fromMessage(m);
      seen_ = true;
    });
    return latest_;
  }
  bool waitFor(const std::function<bool(const transport::SimTruth&)>& pred, double timeout) {
    return eventually(
        [&] {
          poll();
          return seen_ && pred(latest_);
        },
        timeout);
  }

 private:
  transport::Topic<transport::SimTruthMsg> topic_;
  transport::Reader<transport::SimTruthMsg> reader_;
  transport::SimTruth latest_;
  bool seen_ = false;
};

double meanAbsDiff(const GrayImage& a, const GrayImage& b) {
  double s = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) s += std::abs(int(a(x, y)) - int(b(x, y)));
  return s / (a.width() * a.height());
}

TEST(WorldProcesses, OneConsistentWorldAcrossProcesses) {
  const std::string worldNs = ns() + "/sim";
  const std::string scenario = std::string(VSR_SCENARIO_DIR) + "/ledge_8m.yaml";
  // The world publishes clock and imu in the controller's namespace.
  Process world(
      "vsr-world", VSR_WORLD_EXE,
      {scenario, "--namespace", worldNs, "--public-namespace", ns(), "--camera-rate", "5"}, false);
  const std::vector<std::string> backend{"--backend", "world", "--world-namespace", worldNs};
  transport::Participant p(domainOptions());
  TruthObserver truth(p, worldNs);
  ASSERT_TRUE(truth.waitFor([](const transport::SimTruth&) { return true; }, 20.0))
      << "vsr-world did not start";
  Process drive("vsr-drive", VSR_DRIVE_EXE, backend);
  Process head("vsr-pantilt", VSR_PANTILT_EXE, backend);
  Process camera("vsr-camera", VSR_CAMERA_EXE, backend);

  transport::DdsDevicesOptions o;
  o.ns = ns();
  o.useSimTime = true;
  transport::DdsDevices rover(p, o);
  const std::string missing = rover.waitForServers(20.0);
  ASSERT_EQ(missing, "") << "missing: " << missing;
  const robot::Devices dev = rover.devices();
  ASSERT_NE(dev.clock, nullptr);

  // Frames on the simulated clock.
  robot::StereoFrame first;
  ASSERT_TRUE(dev.camera->grab(first, 5.0));
  EXPECT_NEAR(first.time, dev.clock->now(), 1.0);
  EXPECT_EQ(first.left.width(), dev.camera->model().width);
  const transport::SimTruth t0 = truth.poll();

  // Drive forward 0.07 m/s for 2 s (20 commands at 10 Hz, as a controller would).
  for (int i = 0; i < 20; ++i) {
    dev.base->command(0.07, 0.0);
    sleepFor(0.1);
  }
  ASSERT_TRUE(truth.waitFor([&](const transport::SimTruth& t) { return t.v > 0.0; }, 2.0));
  const transport::SimTruth moving = truth.poll();
  EXPECT_GT(moving.x - t0.x, 0.06);
  EXPECT_LT(moving.x - t0.x, 0.2);
  EXPECT_NEAR(dev.base->state().odometer, moving.odometer, 0.03);
  // The images changed with the motion (same world seen from further on).
  robot::StereoFrame later;
  ASSERT_TRUE(dev.camera->grab(later, 5.0));
  EXPECT_GT(later.time, first.time);
  EXPECT_GT(meanAbsDiff(first.left, later.left), 1.0);

  // Kill -9 the drive process mid-traverse: vsr-world's watchdog stops the simulated base.
  for (int i = 0; i < 5; ++i) {
    dev.base->command(0.07, 0.0);
    sleepFor(0.1);
  }
  const auto killed = Clock::now();
  drive.kill9();
  ASSERT_TRUE(truth.waitFor([](const transport::SimTruth& t) { return t.v == 0.0; }, 5.0));
  const double stopWall = since(killed);
  std::printf("vsr-drive killed: the simulated base stopped %.3f s later (wall clock)\n", stopWall);
  // Watchdog 0.3 s + the simulator's drive latency (0.1 s) + deceleration at 0.2 m/s^2 from
  // 0.07 m/s (0.35 s), on the simulated clock running at wall speed.
  EXPECT_LT(stopWall, 2 * 0.3 + 0.1 + 0.35 + 0.3);

  // The head: a command to the head process moves the head in the one world.
  dev.head->commandAngles(0.3, -0.2);
  EXPECT_TRUE(truth.waitFor(
      [](const transport::SimTruth& t) {
        return std::abs(t.pan - 0.3) < 0.01 && std::abs(t.tilt + 0.2) < 0.01;
      },
      5.0))
      << truth.poll().pan;
  // The head process reports the same pan once its joint state has caught up with the world's
  // truth (they arrive on separate topics; on a loaded machine one can lag): a bounded wait.
  double headPan = dev.head->state().pan;
  for (int i = 0; i < 100 && std::abs(headPan - truth.poll().pan) >= 0.01; ++i) {
    sleepFor(0.05);
    headPan = dev.head->state().pan;
  }
  EXPECT_NEAR(headPan, truth.poll().pan, 0.01);
}

}  // namespace
}  // namespace vsr::ddstest
