// SPDX-License-Identifier: GPL-2.0-or-later
// The servo's wiring on fake devices (a static stereo pair of a real texture with a known
// disparity): designation, range, state machine, commands, loss and dropped frames. The closed
// loop against the simulator is in tests/closedloop.
#include "vsrover/control/servo.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/core/units.h"
#include "vsrover_test/data.h"
#include "vsrover_test/warp.h"

namespace vsr::control {
namespace {

struct FakeClock : robot::Clock {
  double t = 0.0;
  double now() const override { return t; }
};

struct FakeCamera : robot::StereoCamera {
  robot::CameraModel m;
  GrayImage left, right;
  bool drop = false;
  std::uint64_t seq = 0;
  const FakeClock* clock = nullptr;
  FakeCamera() {
    m.px = 320.0 / std::tan(14.0 * kRadPerDeg);
    m.py = 240.0 / std::tan(13.0 * kRadPerDeg);
  }
  robot::CameraModel model() const override { return m; }
  bool grab(robot::StereoFrame& f, double) override {
    if (drop) return false;
    f.time = clock->t;
    f.sequence = seq++;
    f.left = left;
    f.right = right;
    return true;
  }
  // A textured scene at disparity d (right = left shifted left by d).
  void scene(const char* file, double d) {
    cv::Mat src = test::loadGrayMat(test::dataFile(file));
    cv::Mat big;
    cv::resize(src, big, cv::Size(800, 600), 0, 0, cv::INTER_CUBIC);
    const cv::Mat l = big(cv::Rect(60, 60, 640, 480)).clone();
    test::Motion shift;
    shift.dx = -d;
    left = test::toGrayImage(l);
    right = test::toGrayImage(test::warp(l, shift));
  }
};

struct FakeHead : robot::PanTilt {
  double panRate = 0.0, tiltRate = 0.0;
  int angleCommands = 0;
  robot::HeadLimits limits() const override { return {}; }
  void commandAngles(double, double) override { ++angleCommands; }
  void commandRates(double p, double t) override {
    panRate = p;
    tiltRate = t;
  }
  robot::HeadState state() const override { return {}; }
};

struct FakeBase : robot::DriveBase {
  double v = 0.0, w = 0.0;
  int stops = 0;
  double odometer = 0.0;
  void command(double v_, double w_) override {
    v = v_;
    w = w_;
  }
  void stop() override {
    v = 0.0;
    w = 0.0;
    ++stops;
  }
  robot::BaseState state() const override {
    robot::BaseState s;
    s.odometer = odometer;
    return s;
  }
};

StereoCalibration calibration(const RangeCorrelatorOptions& o) {
  StereoCalibration c;
  c.settings = CalibrationSettings::of(o, Size{640, 480});
  Eigen::MatrixXd cov = Eigen::MatrixXd::Identity(2, 2) * 1e-4;
  c.inverse =
      RangeModel(RangeModelKind::kInverse, {320.0, 0.0}, cov, 0.3, 1.0, 200.0, 0.0, 1.0, 0.1);
  c.preferred = RangeModelKind::kInverse;
  return c;
}

struct ServoRig {
  FakeClock clock;
  FakeCamera camera;
  FakeHead head;
  FakeBase base;
  robot::Devices devices() {
    camera.clock = &clock;
    return robot::Devices{&clock, &camera, &head, &base, nullptr};
  }
};

TEST(Servo, RequiresDevicesAndAMatchingCalibration) {
  ServoRig r;
  robot::Devices d = r.devices();
  const ServoOptions o;
  d.base = nullptr;
  try {
    VisualServo s(d, calibration(o.range), o);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("base"), std::string::npos) << e.what();
  }
  RangeCorrelatorOptions other = o.range;
  other.templateSize = Size{24, 24};
  EXPECT_THROW(VisualServo(r.devices(), calibration(other), o), ConfigError);
  EXPECT_THROW(ServoOptions::preset("fast"), InvalidArgument);
}

TEST(Servo, RefusesAnUntexturedDesignation) {
  ServoRig r;
  r.camera.left = GrayImage(640, 480, 128);
  r.camera.right = r.camera.left;
  const ServoOptions o;
  VisualServo s(r.devices(), calibration(o.range), o);
  s.cycle();
  EXPECT_EQ(s.state(), SupervisorState::kIdle);
  EXPECT_FALSE(s.designate({320.0, 240.0}));
  EXPECT_EQ(s.state(), SupervisorState::kAborted);
  EXPECT_NE(s.transitions().back().reason.find("designation refused"), std::string::npos);
  s.cycle();
  EXPECT_GE(r.base.stops, 1);
}

TEST(Servo, RangesApproachesAndStopsTheBaseOnLoss) {
  for (const char* preset : {"default", "paper"}) {
    SCOPED_TRACE(preset);
    ServoRig r;
    r.camera.scene("gravel.png", 40.0);  // 320 / 40 = 8 m
    const ServoOptions o = ServoOptions::preset(preset);
    VisualServo s(r.devices(), calibration(o.range), o);
    s.cycle();
    ASSERT_TRUE(s.designate({320.0, 240.0}));
    EXPECT_NEAR(s.designationRange(), 8.0, 0.15);
    EXPECT_EQ(s.state(), SupervisorState::kDesignated);
    for (int i = 0; i < 8 && s.state() != SupervisorState::kApproaching; ++i) {
      r.clock.t += o.period;
      s.cycle();
    }
    ASSERT_EQ(s.state(), SupervisorState::kApproaching);
    for (int i = 0; i < 20; ++i) {
      r.clock.t += o.period;
      const CycleRecord& c = s.cycle();
      EXPECT_LE(std::abs(c.sent.v), o.limits.maxSpeed + 1e-12);
      EXPECT_NEAR(c.range, 8.0, 0.15);
      EXPECT_NEAR(c.track.position.x, 320.0, 1.5);
    }
    EXPECT_GT(r.base.v, 0.0);
    // Straight ahead of the mast, which is 0.3 m left of centre: steer the centre at it.
    EXPECT_NEAR(r.base.w, o.drive.steerGain * std::atan2(o.head.mastY, 8.0), 0.005);
    // The scene changes under the tracker: lost within lossCount cycles, base stopped at once.
    r.camera.scene("brick.png", 40.0);
    const int stops = r.base.stops;
    bool lost = false;
    for (int i = 0; i < o.track.loss.lossCount + 2 && !lost; ++i) {
      r.clock.t += o.period;
      const CycleRecord& c = s.cycle();
      lost = c.state == SupervisorState::kLost;
      if (lost) {
        EXPECT_TRUE(c.baseStopped);
        EXPECT_EQ(r.base.v, 0.0);
        EXPECT_GT(r.base.stops, stops);
      }
    }
    EXPECT_TRUE(lost);
    r.clock.t += o.period;
    s.cycle();
    EXPECT_EQ(s.state(), SupervisorState::kSearching);
    EXPECT_GT(r.head.angleCommands, 0);  // the head follows the search pattern
    EXPECT_EQ(s.losses(), 1);
  }
}

TEST(Servo, DroppedFramesStopTheBase) {
  ServoRig r;
  r.camera.scene("gravel.png", 40.0);
  const ServoOptions o;
  VisualServo s(r.devices(), calibration(o.range), o);
  s.cycle();
  ASSERT_TRUE(s.designate({320.0, 240.0}));
  for (int i = 0; i < 10 && s.state() != SupervisorState::kApproaching; ++i) {
    r.clock.t += o.period;
    s.cycle();
  }
  ASSERT_EQ(s.state(), SupervisorState::kApproaching);
  for (int i = 0; i < 5; ++i) {
    r.clock.t += o.period;
    s.cycle();
  }
  ASSERT_GT(r.base.v, 0.0);
  r.camera.drop = true;
  const int stops = r.base.stops;
  for (int i = 0; i < o.maxDroppedFrames - 1; ++i) {
    r.clock.t += o.period;
    EXPECT_FALSE(s.cycle().frame);
    EXPECT_EQ(r.base.stops, stops);  // a short gap keeps driving
  }
  r.clock.t += o.period;
  s.cycle();
  EXPECT_GT(r.base.stops, stops);
  EXPECT_EQ(r.base.v, 0.0);
}

}  // namespace
}  // namespace vsr::control
