// SPDX-License-Identifier: GPL-2.0-or-later
// Geometry of the simulator against hand-computed cases: projection (against ViSP), stereo
// disparity = f B / Z, mast offset and pan/tilt, chassis on rocks (roll jolt, bisecting mast).
#include <cmath>
#include <numbers>

#include <visp3/core/vpMeterPixelConversion.h>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"
#include "vsrover/sim/camera.h"
#include "vsrover/sim/rover.h"
#include "vsrover/sim/simulator.h"

namespace vsr::sim {
namespace {

using testing::apply;
using testing::origin;

TEST(Camera, IntrinsicsFromFieldOfView) {
  const CameraIntrinsics c = CameraIntrinsics::fromFov(640, 480, 28.0, 26.0);
  EXPECT_NEAR(c.px, 320.0 / std::tan(14.0 * kRadPerDeg), 1e-9);
  EXPECT_NEAR(c.py, 240.0 / std::tan(13.0 * kRadPerDeg), 1e-9);
  EXPECT_DOUBLE_EQ(c.u0, 319.5);
  EXPECT_DOUBLE_EQ(c.v0, 239.5);
  // A point at the edge of the field of view lands on the outer pixel edge.
  const auto p = c.project(Eigen::Vector3d(std::tan(14.0 * kRadPerDeg), 0.0, 1.0));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 639.5, 1e-9);
  const auto q = c.project(Eigen::Vector3d(0.0, -std::tan(13.0 * kRadPerDeg), 1.0));
  ASSERT_TRUE(q.has_value());
  EXPECT_NEAR(q->y, -0.5, 1e-9);
  // Same as ViSP's conversion, and the ray inverts the projection.
  double u = 0.0;
  double v = 0.0;
  vpMeterPixelConversion::convertPoint(c.visp(), 0.1 / 3.0, -0.05 / 3.0, u, v);
  const auto r = c.project(Eigen::Vector3d(0.1, -0.05, 3.0));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->x, u, 1e-9);
  EXPECT_NEAR(r->y, v, 1e-9);
  EXPECT_TRUE(c.ray(*r).isApprox(Eigen::Vector3d(0.1 / 3.0, -0.05 / 3.0, 1.0), 1e-12));
  EXPECT_FALSE(c.project(Eigen::Vector3d(0.0, 0.0, -1.0)).has_value());
  EXPECT_THROW((void)CameraIntrinsics::fromFov(640, 480, 0.5, 26.0), InvalidArgument);
}

// The rover at the origin of flat ground, head level and straight ahead.
class FlatRover : public ::testing::Test {
 protected:
  FlatRover()
      : sim_(world(), testing::idealOptions(), TargetSpec{"board", 0.0, 0.5}, DataPath(), 1) {}
  static WorldSpec world() {
    WorldSpec w = testing::flatWorld();
    w.features.push_back(testing::board("board", 8.0, 0.0, 1.5, 1.0, 1.0, 200.0));
    return w;
  }
  Simulator sim_;
};

TEST_F(FlatRover, MastOffsetPutsTheCamerasWhereTheDesignSays) {
  const DriveOptions& d = sim_.options().drive;
  const StereoOptions& c = sim_.options().cameras;
  const Truth t = sim_.truth();
  EXPECT_NEAR(t.chassis.z, d.wheelRadius, 1e-12);  // body origin at the middle axle
  // Pan axis 1.3 m above the centre axle, 0.3 m left; cameras ahead of the tilt axis, +-B/2.
  const Eigen::Vector3d left = origin(t.wMcLeft);
  const Eigen::Vector3d right = origin(t.wMcRight);
  EXPECT_TRUE(left.isApprox(
      Eigen::Vector3d(c.forwardOffset, 0.3 + c.baseline / 2, d.wheelRadius + 1.3), 1e-12));
  EXPECT_TRUE(right.isApprox(
      Eigen::Vector3d(c.forwardOffset, 0.3 - c.baseline / 2, d.wheelRadius + 1.3), 1e-12));
}

TEST_F(FlatRover, PointAheadProjectsWithDisparityFocalTimesBaselineOverDepth) {
  const Truth t = sim_.truth();
  const CameraIntrinsics& cam = sim_.rig().intrinsics();
  const double B = sim_.options().cameras.baseline;
  for (double Z : {2.0, 5.0, 12.5}) {
    // Straight ahead of the left camera, 0.2 m lower.
    const Eigen::Vector3d P = origin(t.wMcLeft) + Eigen::Vector3d(Z, 0.0, -0.2);
    const Eigen::Vector3d pl = apply(t.wMcLeft.inverse(), P);
    const Eigen::Vector3d pr = apply(t.wMcRight.inverse(), P);
    EXPECT_NEAR(pl.z(), Z, 1e-12);
    const Point2d ul = *cam.project(pl);
    const Point2d ur = *cam.project(pr);
    EXPECT_NEAR(ul.x, cam.u0, 1e-9);                     // straight ahead
    EXPECT_NEAR(ul.y, cam.v0 + cam.py * 0.2 / Z, 1e-9);  // below: larger row
    EXPECT_NEAR(ur.y, ul.y, 1e-9);                       // rectified pair: same row
    EXPECT_NEAR(ul.x - ur.x, cam.px * B / Z, 1e-9);      // disparity = f B / Z
    // ViSP agrees.
    double u = 0.0;
    double v = 0.0;
    vpMeterPixelConversion::convertPoint(cam.visp(), pr.x() / pr.z(), pr.y() / pr.z(), u, v);
    EXPECT_NEAR(u, ur.x, 1e-9);
    EXPECT_NEAR(v, ur.y, 1e-9);
  }
}

TEST_F(FlatRover, TruthOfTheTargetMatchesAProjectionByHand) {
  sim_.pointHeadAt(sim_.target());
  const Truth t = sim_.truth();
  const CameraIntrinsics& cam = sim_.rig().intrinsics();
  EXPECT_NEAR(t.left.pixel.x, cam.u0, 1e-6);  // centred by pointHeadAt
  EXPECT_NEAR(t.left.pixel.y, cam.v0, 1e-6);
  EXPECT_TRUE(t.left.inImage && t.right.inImage);
  const Eigen::Vector3d pr = apply(t.wMcRight.inverse(), t.target);
  EXPECT_NEAR(t.right.pixel.x, cam.u0 + cam.px * pr.x() / pr.z(), 1e-9);
  EXPECT_NEAR(t.disparity, t.left.pixel.x - t.right.pixel.x, 1e-12);
  // The board's front face is at x = 8 (patch facing -x, no relief), centre at 1.5 m height.
  EXPECT_NEAR(t.target.x(), 8.0, 1e-9);
  EXPECT_NEAR(t.target.z(), 1.5, 1e-9);
  const Eigen::Vector3d mid = (origin(t.wMcLeft) + origin(t.wMcRight)) / 2;
  EXPECT_NEAR(t.range, (t.target - mid).norm(), 1e-12);
  EXPECT_NEAR(t.groundDistance, std::hypot(t.target.x(), t.target.y()), 1e-12);
}

TEST_F(FlatRover, PanAndTiltRotateTheViewAboutTheMast) {
  const StereoOptions& c = sim_.options().cameras;
  const double mastTop = sim_.options().drive.wheelRadius + 1.3;
  // A point 6 m from the pan axis at azimuth 30 deg, on the left camera's line of sight when the
  // head pans by 30 deg: pan axis + R(30)(f, B/2, 0) + R(30)(6, 0, 0).
  const double pan = 30.0 * kRadPerDeg;
  const Eigen::Vector3d axis(0.0, 0.3, mastTop);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d P = axis + R * Eigen::Vector3d(c.forwardOffset + 6.0, c.baseline / 2, 0.0);
  const auto [p, t] = sim_.headAnglesFor(P);
  EXPECT_NEAR(p, pan, 1e-9);
  EXPECT_NEAR(t, 0.0, 1e-9);
  // Tilt down by 20 deg: the line of sight from the left camera drops at 20 deg.
  const double tilt = -20.0 * kRadPerDeg;
  const Eigen::Matrix3d Rt = Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d Q = axis + Rt * Eigen::Vector3d(c.forwardOffset + 4.0, c.baseline / 2, 0.0);
  const auto [p2, t2] = sim_.headAnglesFor(Q);
  EXPECT_NEAR(p2, 0.0, 1e-9);
  EXPECT_NEAR(t2, tilt, 1e-9);
  // Placing the head there centres the point.
  sim_.pointHeadAt(Q);
  const Eigen::Vector3d q = apply(sim_.truth().wMcLeft.inverse(), Q);
  EXPECT_NEAR(q.x() / q.z(), 0.0, 1e-9);
  EXPECT_NEAR(q.y() / q.z(), 0.0, 1e-9);
  // The left camera's optical axis after panning 90 deg points along world +y.
  sim_.pointHeadAt(axis + Eigen::Vector3d(-c.baseline / 2, 10.0, 0.0));
  EXPECT_NEAR(sim_.truth().pan, 90.0 * kRadPerDeg, 1e-6);
  const vpHomogeneousMatrix wMc = sim_.truth().wMcLeft;
  EXPECT_NEAR(wMc[1][2], 1.0, 1e-9);  // camera z axis = world +y
}

TerrainOptions flatWithRocks(std::vector<Rock> rocks) {
  TerrainOptions t;
  t.originX = -5;
  t.originY = -5;
  t.sizeX = 10;
  t.sizeY = 10;
  t.spacing = 0.1;
  t.rocks = std::move(rocks);
  return t;
}

TEST(Chassis, RockUnderOneMiddleWheelRollsTheMastByHalfTheAxleRoll) {
  const DriveOptions d;
  const double h = 0.056;
  // A broad rock centred under the middle left wheel (body y = +track/2).
  const Terrain terrain(flatWithRocks({Rock{0.0, d.track / 2, h, 0.6}}), 1);
  const ChassisState c = settleChassis(terrain, d, 0.0, 0.0, 0.0);
  EXPECT_NEAR(c.wheelZ[2], h, 1e-12);  // middle left on the rock top
  EXPECT_NEAR(c.axleRoll[1], std::atan2(c.wheelZ[2] - c.wheelZ[3], d.track), 1e-12);
  // roll = (phi_front + 2 phi_mid + phi_rear) / 4 with the others' rolls from their own wheels.
  EXPECT_NEAR(c.roll, (c.axleRoll[0] + 2 * c.axleRoll[1] + c.axleRoll[2]) / 4, 1e-12);
  EXPECT_GT(c.roll, 0.0);  // left side up
  // The paper's jolt: about 2 degrees.
  EXPECT_NEAR(c.roll / kRadPerDeg, 2.0, 0.25);
  // Without the rock: level.
  const Terrain flat(flatWithRocks({}), 1);
  const ChassisState level = settleChassis(flat, d, 0.0, 0.0, 0.0);
  EXPECT_NEAR(level.roll, 0.0, 1e-12);
  EXPECT_NEAR(level.pitch, 0.0, 1e-12);
}

TEST(Chassis, MastBisectsTheFrontAndRearSegmentPitch) {
  const DriveOptions d;
  // A ridge under both front wheels only.
  const double h = 0.08;
  const Terrain terrain(flatWithRocks({Rock{d.axleSpacing, d.track / 2, h, 0.3},
                                       Rock{d.axleSpacing, -d.track / 2, h, 0.3}}),
                        1);
  const ChassisState c = settleChassis(terrain, d, 0.0, 0.0, 0.0);
  EXPECT_NEAR(c.frontPitch, std::atan2(h, d.axleSpacing), 1e-9);
  EXPECT_NEAR(c.rearPitch, 0.0, 1e-12);
  EXPECT_NEAR(c.pitch, c.frontPitch / 2, 1e-12);
  EXPECT_NEAR(c.roll, 0.0, 1e-12);
  // The mast follows the body: the pan axis tilts back by the bisected pitch.
  const vpHomogeneousMatrix wMb = c.wMb();
  const Eigen::Vector3d top = apply(wMb, Eigen::Vector3d(0, 0, 1.3));
  EXPECT_NEAR(top.x(), -1.3 * std::sin(c.pitch), 1e-9);  // nose up: the mast leans back
  // Turned by 90 degrees the same rocks lie under the left wheels: roll instead of pitch.
  const ChassisState turned =
      settleChassis(terrain, d, d.axleSpacing - d.track / 2, d.track / 2, -90.0 * kRadPerDeg);
  EXPECT_GT(std::abs(turned.roll), 0.01);
}

TEST(Chassis, SlopeSetsPitchAndHeight) {
  const DriveOptions d;
  TerrainOptions t = flatWithRocks({});
  TerrainComponent ramp;
  ramp.type = TerrainComponent::Type::kRamp;
  ramp.angleDeg = 20.0;
  ramp.start = -20.0;
  ramp.length = 40.0;
  ramp.blend = 0.0;
  t.components.push_back(ramp);
  const Terrain terrain(t, 1);
  const ChassisState c = settleChassis(terrain, d, 0.0, 0.0, 0.0);
  EXPECT_NEAR(c.pitch, 20.0 * kRadPerDeg, 0.002);
  EXPECT_NEAR(c.roll, 0.0, 1e-9);
  // Facing across the slope (yaw 90 deg): roll, left side (toward -x) down.
  const ChassisState across = settleChassis(terrain, d, 0.0, 0.0, 90.0 * kRadPerDeg);
  EXPECT_NEAR(across.roll, -20.0 * kRadPerDeg, 0.002);
  EXPECT_NEAR(across.pitch, 0.0, 1e-6);
}

}  // namespace
}  // namespace vsr::sim
