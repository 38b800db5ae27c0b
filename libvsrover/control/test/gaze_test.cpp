// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/gaze.h"

#include <cmath>
#include <numbers>

#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>

#include <gtest/gtest.h>

#include "paper_camera.h"

#include "vsrover/core/error.h"
#include "vsrover/core/units.h"

namespace vsr::control {
namespace {

using test::paperCamera;

// A rover on flat ground at (x, y, yaw) with its head, looking at a world point: the kinematic
// truth the servo is tested against (independent of the servo's own Jacobians).
struct GazeRig {
  HeadGeometry g;
  robot::CameraModel cam = paperCamera();
  double x = 0.0, y = 0.0, yaw = 0.0;
  double pan = 0.0, tilt = 0.0;
  vpColVector P{0.0, 0.0, 0.0, 1.0};

  vpHomogeneousMatrix wMb() const {
    return vpHomogeneousMatrix(vpTranslationVector(x, y, 0.0),
                               vpRotationMatrix(vpThetaUVector(0.0, 0.0, yaw)));
  }
  Point2d pixel() const {
    const vpColVector c = (wMb() * g.bMc(pan, tilt)).inverse() * P;
    return Point2d{cam.u0 + cam.px * c[0] / c[2], cam.v0 + cam.py * c[1] / c[2]};
  }
  double depth() const { return ((wMb() * g.bMc(pan, tilt)).inverse() * P)[2]; }
};

vpColVector worldPoint(double x, double y, double z) {
  return vpColVector{x, y, z, 1.0};
}

// Runs the servo for n steps of dt with the base moving at (v, w); returns the last error.
double run(GazeController& servo, GazeRig& r, int n, double dt, double v, double w,
           double* maxError = nullptr) {
  double err = 0.0;
  for (int k = 0; k < n; ++k) {
    GazeInput in;
    in.feature = r.pixel();
    in.depth = r.depth();
    in.pan = r.pan;
    in.tilt = r.tilt;
    in.v = v;
    in.w = w;
    const GazeCommand c = servo.compute(in);
    err = c.errorNorm;
    if (maxError != nullptr && k > n / 2) *maxError = std::max(*maxError, err);
    // Integrate the head and the base over dt in small steps.
    for (int s = 0; s < 10; ++s) {
      const double h = dt / 10.0;
      r.pan += c.panRate * h;
      r.tilt += c.tiltRate * h;
      r.x += v * std::cos(r.yaw) * h;
      r.y += v * std::sin(r.yaw) * h;
      r.yaw += w * h;
    }
  }
  return err;
}

TEST(Gaze, CentresTheFeatureAndStopsInTheDeadband) {
  GazeRig r;
  r.P = worldPoint(8.0, -1.0, 0.4);
  r.pan = -0.1;  // off by several degrees in both axes
  r.tilt = 0.0;
  const Point2d start = r.pixel();
  ASSERT_GT(std::hypot(start.x - r.cam.u0, start.y - r.cam.v0), 80.0);
  GazeController servo(GazeOptions{}, r.g, r.cam);
  const double err = run(servo, r, 40, 0.1, 0.0, 0.0);
  EXPECT_LE(err, GazeOptions{}.deadbandPx + 0.5);
  // In the deadband the feedback is zero: with a still base the head stops.
  GazeInput in;
  in.feature = r.pixel();
  in.depth = r.depth();
  in.pan = r.pan;
  in.tilt = r.tilt;
  const GazeCommand c = servo.compute(in);
  if (c.inDeadband) {
    EXPECT_EQ(c.panRate, 0.0);
    EXPECT_EQ(c.tiltRate, 0.0);
  } else {
    EXPECT_LT(c.errorNorm, 2.5);
  }
}

TEST(Gaze, ErrorSignsMoveTheHeadTheRightWay) {
  const GazeRig r;
  GazeController servo(GazeOptions{}, r.g, r.cam);
  GazeInput in;
  in.depth = 10.0;
  in.feature = Point2d{r.cam.u0 + 50.0, r.cam.v0};  // feature right of centre: pan right (-)
  GazeCommand c = servo.compute(in);
  EXPECT_LT(c.panRate, 0.0);
  EXPECT_NEAR(c.tiltRate, 0.0, 1e-3);
  in.feature = Point2d{r.cam.u0, r.cam.v0 - 50.0};  // above centre: tilt up (+)
  c = servo.compute(in);
  EXPECT_GT(c.tiltRate, 0.0);
  EXPECT_NEAR(c.panRate, 0.0, 1e-3);
  // Proportional: rate ~ lambda * angle error at small errors.
  in.feature = Point2d{r.cam.u0 + 10.0, r.cam.v0};
  c = servo.compute(in);
  EXPECT_NEAR(-c.panRate, c.lambda * 10.0 / r.cam.px, 0.1 * c.lambda * 10.0 / r.cam.px);
}

TEST(Gaze, DeadbandZeroesSinglePixelJitter) {
  const GazeRig r;
  GazeOptions o;
  o.deadbandPx = 1.5;
  GazeController servo(o, r.g, r.cam);
  GazeInput in;
  in.depth = 10.0;
  in.feature = Point2d{r.cam.u0 + 1.0, r.cam.v0 - 0.8};
  GazeCommand c = servo.compute(in);
  EXPECT_TRUE(c.inDeadband);
  EXPECT_EQ(c.panRate, 0.0);
  EXPECT_EQ(c.tiltRate, 0.0);
  in.feature = Point2d{r.cam.u0 + 2.0, r.cam.v0};
  c = servo.compute(in);
  EXPECT_FALSE(c.inDeadband);
  EXPECT_LT(c.panRate, 0.0);
}

TEST(Gaze, SaturationKeepsTheDirection) {
  const GazeRig r;
  GazeOptions o;
  o.maxRate = 0.2;
  GazeController servo(o, r.g, r.cam);
  GazeInput in;
  in.depth = 10.0;
  in.feature = Point2d{r.cam.u0 + 300.0, r.cam.v0 + 150.0};
  const GazeCommand c = servo.compute(in);
  EXPECT_TRUE(c.saturated);
  EXPECT_LE(std::abs(c.panRate), 0.2 + 1e-12);
  EXPECT_LE(std::abs(c.tiltRate), 0.2 + 1e-12);
  EXPECT_NEAR(std::max(std::abs(c.panRate), std::abs(c.tiltRate)), 0.2, 1e-9);
  // Unsaturated ratio of the small-error law: pan/tilt ~ (300 / px) / (150 / py).
  const double ratio = (300.0 / r.cam.px) / (150.0 / r.cam.py);
  EXPECT_LT(c.panRate, 0.0);   // right of centre: pan right
  EXPECT_LT(c.tiltRate, 0.0);  // below centre: tilt down
  EXPECT_NEAR(c.panRate / c.tiltRate, ratio, 0.15 * ratio);
}

TEST(Gaze, FeedForwardCancelsTheBaseYawRate) {
  const GazeRig r;
  GazeController servo(GazeOptions{}, r.g, r.cam);
  GazeInput in;
  in.depth = 10.0;
  in.feature = Point2d{r.cam.u0, r.cam.v0};
  in.w = 0.2;  // base turning left: the head must pan right as fast
  const GazeCommand c = servo.compute(in);
  EXPECT_NEAR(c.panRate, -0.2, 0.01);
  EXPECT_NEAR(c.tiltRate, 0.0, 0.01);
  EXPECT_NEAR(c.feedForwardPan, c.panRate, 1e-9);
}

// Closed loop on the kinematic rig while the base drives and turns: the feed-forward holds the
// gaze within the deadband, feedback alone lags by about w / lambda.
TEST(Gaze, FeedForwardHoldsTheGazeWhileTheBaseTurns) {
  for (bool ff : {true, false}) {
    GazeRig r;
    r.P = worldPoint(12.0, 2.0, 0.5);
    GazeOptions o;
    o.feedForward = ff;
    GazeController servo(o, r.g, r.cam);
    run(servo, r, 30, 0.1, 0.0, 0.0);  // centre first
    double worst = 0.0;
    run(servo, r, 60, 0.1, 0.08, 0.15, &worst);
    if (ff) {
      EXPECT_LT(worst, 4.0) << "with feed-forward";
    } else {
      EXPECT_GT(worst, 10.0) << "feedback alone should lag";
    }
  }
}

TEST(Gaze, FeedbackOffLeavesOnlyTheFeedForward) {
  const GazeRig r;
  GazeController servo(GazeOptions{}, r.g, r.cam);
  GazeInput in;
  in.depth = 10.0;
  in.feature = Point2d{r.cam.u0 + 80.0, r.cam.v0};
  in.feedback = false;
  const GazeCommand c = servo.compute(in);
  EXPECT_EQ(c.panRate, 0.0);
  EXPECT_EQ(c.tiltRate, 0.0);
}

TEST(Gaze, PredictImageMotionMatchesProjection) {
  GazeRig r;
  r.P = worldPoint(10.0, 1.0, 0.5);
  r.pan = 0.1;
  r.tilt = -0.05;
  const Point2d a = r.pixel();
  const double Z = r.depth();
  // Head turn only.
  GazeRig r2 = r;
  r2.pan += 0.01;
  r2.tilt -= 0.005;
  Point2d b = r2.pixel();
  Point2d d = predictImageMotion(r.g, r.cam, a, Z, r.pan, r.tilt, 0.01, -0.005, BodyMotion{});
  EXPECT_NEAR(d.x, b.x - a.x, 0.3);
  EXPECT_NEAR(d.y, b.y - a.y, 0.3);
  EXPECT_GT(std::abs(d.x), 10.0);
  // Base moves forward 0.2 m and turns 0.01 rad.
  GazeRig r3 = r;
  r3.x += 0.2;
  r3.yaw += 0.01;
  b = r3.pixel();
  BodyMotion m;
  m.forward = 0.2;
  m.yaw = 0.01;
  d = predictImageMotion(r.g, r.cam, a, Z, r.pan, r.tilt, 0.0, 0.0, m);
  EXPECT_NEAR(d.x, b.x - a.x, 0.5);
  EXPECT_NEAR(d.y, b.y - a.y, 0.5);
}

TEST(Gaze, OptionsValidate) {
  GazeOptions o;
  EXPECT_NO_THROW(o.validate());
  EXPECT_NO_THROW(GazeOptions::paper().validate());
  o.lambdaFar = o.lambdaNear * 2.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = GazeOptions{};
  o.maxRate = 0.0;
  try {
    o.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("max_rate"), std::string::npos);
  }
}

}  // namespace
}  // namespace vsr::control
