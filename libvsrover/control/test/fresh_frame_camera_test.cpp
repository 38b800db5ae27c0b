// SPDX-License-Identifier: GPL-2.0-or-later
// FreshFrameCamera: frames older than maxAge on the controller's clock never reach it.
#include "vsrover/control/fresh_frame_camera.h"

#include <deque>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::control {
namespace {

class FixedClock : public robot::Clock {
 public:
  [[nodiscard]] double now() const override { return t; }
  double t = 0.0;
};

// Hands out queued frames (by capture time), then times out at once.
class QueueCamera : public robot::StereoCamera {
 public:
  [[nodiscard]] robot::CameraModel model() const override {
    robot::CameraModel m;
    m.width = 8;
    m.height = 6;
    return m;
  }
  bool grab(robot::StereoFrame& frame, double) override {
    ++grabs;
    if (times.empty()) return false;
    frame = robot::StereoFrame{};
    frame.time = times.front();
    frame.left = GrayImage(8, 6);
    frame.right = GrayImage(8, 6);
    times.pop_front();
    return true;
  }
  std::deque<double> times;
  int grabs = 0;
};

TEST(FreshFrameCamera, DropsStaleFramesAndPassesFreshOnes) {
  QueueCamera inner;
  FixedClock clock;
  clock.t = 10.0;
  FreshFrameCamera cam(inner, clock, {.maxAge = 0.3});
  EXPECT_EQ(cam.model().width, 8);

  inner.times = {9.0, 9.5, 9.8};  // 1.0 and 0.5 s old: stale; 0.2 s: fresh
  robot::StereoFrame f;
  ASSERT_TRUE(cam.grab(f, 1.0));
  EXPECT_DOUBLE_EQ(f.time, 9.8);
  EXPECT_EQ(f.left.width(), 8);
  EXPECT_EQ(cam.stale(), 2U);
  EXPECT_NEAR(cam.lastStaleAge(), 0.5, 1e-12);
  EXPECT_NEAR(cam.lastAge(), 0.2, 1e-12);

  inner.times = {9.6};  // only a stale one: the grab fails like a dropped frame
  const robot::StereoFrame before = f;
  EXPECT_FALSE(cam.grab(f, 0.05));
  EXPECT_EQ(cam.stale(), 3U);
  EXPECT_DOUBLE_EQ(f.time, before.time) << "a refused frame must not be handed out";

  inner.times = {10.0};  // fresh again
  ASSERT_TRUE(cam.grab(f, 0.05));
  EXPECT_DOUBLE_EQ(f.time, 10.0);
  EXPECT_EQ(cam.stale(), 3U);
}

TEST(FreshFrameCamera, TimesOutWithoutFramesAndValidatesItsOption) {
  QueueCamera inner;
  FixedClock clock;
  FreshFrameCamera cam(inner, clock);
  robot::StereoFrame f;
  EXPECT_FALSE(cam.grab(f, 0.01));
  EXPECT_EQ(cam.stale(), 0U);
  EXPECT_THROW(FreshFrameCamera(inner, clock, {.maxAge = 0.0}), InvalidArgument);
  EXPECT_THROW(FreshFrameCamera(inner, clock, {.maxAge = -1.0}), InvalidArgument);
  try {
    FreshFrameOptions{.maxAge = 100.0}.validate();
    FAIL() << "max_frame_age 100 s accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("max_frame_age"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsr::control
