// SPDX-License-Identifier: GPL-2.0-or-later
// CameraServer and DdsStereoCamera in one process: real 640x480 imagery arrives pixel-exact and
// paired, the camera model survives camera_info, and the fault drills drop and delay frames.
#include "vsrover/transport/camera.h"

#include <chrono>
#include <cstring>
#include <thread>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "test_domain.h"

#include "vsrover_test/data.h"

namespace vsr::transport {
namespace {

using test::testDomainOptions;
using test::testNamespace;

// A 640x480 stereo pair cut from a real texture (the right view 12 px to the side).
robot::StereoFrame realFrame(double time, int shift = 0) {
  const cv::Mat tex = vsr::test::loadGrayMat(vsr::test::dataFile("gravel.png"));
  cv::Mat big;
  cv::resize(tex, big, cv::Size(700, 520), 0, 0, cv::INTER_LINEAR);
  robot::StereoFrame f;
  f.time = time;
  f.left = vsr::test::toGrayImage(big(cv::Rect(20 + shift, 10, 640, 480)).clone());
  f.right = vsr::test::toGrayImage(big(cv::Rect(32 + shift, 10, 640, 480)).clone());
  return f;
}

bool same(const GrayImage& a, const GrayImage& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.width()) * a.height()) == 0;
}

// Best-effort samples written before the reader matched are lost: wait for the match.
bool waitSubscribed(const CameraServer& server) {
  for (int i = 0; i < 1000; ++i) {
    if (server.subscribers() >= 1) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

class CameraTest : public ::testing::Test {
 protected:
  Participant serverSide_{testDomainOptions()};
  Participant clientSide_{testDomainOptions()};
  robot::CameraModel model_{640, 480, 1282.0, 1041.0, 319.5, 239.5, 0.25};
};

TEST_F(CameraTest, FramesArrivePixelExactAndPairedWithTheModel) {
  CameraServer server(serverSide_, model_, {}, testNamespace());
  DdsStereoCamera client(clientSide_, DdsStereoCameraOptions{testNamespace()});
  ASSERT_TRUE(client.waitForServer(5.0));
  const robot::CameraModel m = client.model();
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_DOUBLE_EQ(m.px, 1282.0);
  EXPECT_DOUBLE_EQ(m.py, 1041.0);
  EXPECT_DOUBLE_EQ(m.u0, 319.5);
  EXPECT_DOUBLE_EQ(m.v0, 239.5);
  EXPECT_NEAR(m.baseline, 0.25, 1e-12);
  ASSERT_TRUE(waitSubscribed(server));
  std::uint64_t lastSeq = 0;
  for (int i = 0; i < 5; ++i) {
    const robot::StereoFrame sent = realFrame(100.0 + 0.1 * i, i);
    server.publish(sent);
    robot::StereoFrame got;
    ASSERT_TRUE(client.grab(got, 2.0)) << "frame " << i;
    EXPECT_DOUBLE_EQ(got.time, sent.time);
    EXPECT_TRUE(same(got.left, sent.left)) << "frame " << i;
    EXPECT_TRUE(same(got.right, sent.right)) << "frame " << i;
    EXPECT_EQ(got.sequence, lastSeq + 1);
    lastSeq = got.sequence;
    EXPECT_GE(client.lastTiming().transportLatency, 0.0);
    EXPECT_LT(client.lastTiming().transportLatency, 1.0);
  }
  robot::StereoFrame none;
  EXPECT_FALSE(client.grab(none, 0.2));  // nothing newer
  EXPECT_EQ(server.published(), 5U);
}

TEST_F(CameraTest, DropDrillDropsEveryNthFrame) {
  CameraServerOptions o;
  o.dropEvery = 3;
  CameraServer server(serverSide_, model_, o, testNamespace());
  DdsStereoCamera client(clientSide_, DdsStereoCameraOptions{testNamespace()});
  ASSERT_TRUE(client.waitForServer(5.0));
  ASSERT_TRUE(waitSubscribed(server));
  std::vector<double> times;
  for (int i = 1; i <= 6; ++i) {
    server.publish(realFrame(10.0 * i));
    robot::StereoFrame got;
    if (client.grab(got, 0.5)) times.push_back(got.time);
  }
  EXPECT_EQ(times, (std::vector<double>{10.0, 20.0, 40.0, 50.0}));
  EXPECT_EQ(server.dropped(), 2U);
}

TEST_F(CameraTest, DelayDrillHoldsFramesBack) {
  CameraServerOptions o;
  o.delay = 0.15;
  CameraServer server(serverSide_, model_, o, testNamespace());
  DdsStereoCamera client(clientSide_, DdsStereoCameraOptions{testNamespace()});
  ASSERT_TRUE(client.waitForServer(5.0));
  ASSERT_TRUE(waitSubscribed(server));
  const robot::StereoFrame sent = realFrame(realtimeNow());
  server.publish(sent);
  EXPECT_EQ(server.published(), 0U);
  const auto handed = std::chrono::steady_clock::now();
  robot::StereoFrame got;
  bool ok = false;
  while (!ok && std::chrono::steady_clock::now() - handed < std::chrono::seconds(3)) {
    std::this_thread::sleep_for(std::chrono::duration<double>(server.process()));
    ok = client.grab(got, 0.0);
  }
  ASSERT_TRUE(ok);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - handed).count();
  EXPECT_GE(waited, 0.15);
  EXPECT_GE(client.lastTiming().age, 0.15);
  EXPECT_TRUE(same(got.left, sent.left));
}

TEST_F(CameraTest, WrongSizesAndBadOptionsAreRefused) {
  CameraServer server(serverSide_, model_, {}, testNamespace());
  robot::StereoFrame f;
  f.left = GrayImage(320, 240);
  f.right = GrayImage(320, 240);
  EXPECT_THROW(server.publish(f), SizeError);
  CameraServerOptions o;
  o.dropEvery = 1;
  EXPECT_THROW(o.validate(), InvalidArgument);
  robot::CameraModel bad = model_;
  bad.baseline = 0.0;
  EXPECT_THROW(CameraServer(serverSide_, bad, {}, testNamespace() + "_b"), InvalidArgument);
  DdsStereoCamera client(clientSide_, DdsStereoCameraOptions{testNamespace() + "_none"});
  EXPECT_THROW((void)client.model(), DdsError);
}

}  // namespace
}  // namespace vsr::transport
