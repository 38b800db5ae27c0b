// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/head_geometry.h"

#include <cmath>
#include <numbers>

#include <visp3/core/vpThetaUVector.h>

#include <gtest/gtest.h>

#include "paper_camera.h"

#include "vsrover/core/error.h"
#include "vsrover/core/units.h"

namespace vsr::control {
namespace {

using test::paperCamera;

vpColVector point(double x, double y, double z) {
  return vpColVector{x, y, z, 1.0};
}

// Pixel of body-frame point P in the left camera for the head angles (and a chassis attitude
// applied as a level frame <- body rotation).
Point2d project(const HeadGeometry& g, const robot::CameraModel& cam, const vpColVector& P,
                double pan, double tilt) {
  const vpColVector c = g.bMc(pan, tilt).inverse() * P;
  return Point2d{cam.u0 + cam.px * c[0] / c[2], cam.v0 + cam.py * c[1] / c[2]};
}

TEST(HeadGeometry, CameraLooksAlongTheBodyAtZeroAngles) {
  const HeadGeometry g;
  const vpHomogeneousMatrix bMc = g.bMc(0.0, 0.0);
  // Optical axis (camera z) along body x, image x (camera x) to the body's right (-y).
  EXPECT_NEAR(bMc[0][2], 1.0, 1e-12);
  EXPECT_NEAR(bMc[1][0], -1.0, 1e-12);
  EXPECT_NEAR(bMc[2][1], -1.0, 1e-12);
  EXPECT_NEAR(bMc[0][3], g.mastX + g.cameraForward, 1e-12);
  EXPECT_NEAR(bMc[1][3], g.mastY + g.cameraLeft, 1e-12);
  EXPECT_NEAR(bMc[2][3], g.mastZ + g.cameraUp, 1e-12);
}

TEST(HeadGeometry, PanLeftAndTiltUpMoveTheOpticalAxis) {
  const HeadGeometry g;
  const vpHomogeneousMatrix a = g.bMc(20.0 * kRadPerDeg, 0.0);
  EXPECT_GT(a[1][2], 0.3);  // optical axis has a +y (left) component
  const vpHomogeneousMatrix b = g.bMc(0.0, 15.0 * kRadPerDeg);
  EXPECT_NEAR(b[2][2], std::sin(15.0 * kRadPerDeg), 1e-12);  // looks up
}

// eJe must be the head-frame twist per joint rate: compare with finite differences of bMh.
TEST(HeadGeometry, JacobianMatchesFiniteDifferences) {
  const HeadGeometry g;
  const double h = 1e-6;
  for (double pan : {-1.0, 0.0, 0.7}) {
    for (double tilt : {-0.6, 0.0, 0.3}) {
      const vpMatrix J = HeadGeometry::eJe(tilt);
      for (int k = 0; k < 2; ++k) {
        const vpHomogeneousMatrix m0 = g.bMh(pan, tilt);
        const vpHomogeneousMatrix m1 = g.bMh(pan + (k == 0 ? h : 0.0), tilt + (k == 1 ? h : 0.0));
        const vpHomogeneousMatrix d = m0.inverse() * m1;  // motion expressed in the head frame
        const vpThetaUVector tu(d.getRotationMatrix());
        for (unsigned int i = 0; i < 3; ++i) {
          EXPECT_NEAR(d[i][3] / h, J[i][static_cast<unsigned int>(k)], 1e-5);
          EXPECT_NEAR(tu[i] / h, J[i + 3][static_cast<unsigned int>(k)], 1e-5)
              << "pan " << pan << " tilt " << tilt << " joint " << k << " axis " << i;
        }
      }
    }
  }
}

TEST(HeadGeometry, ImageRollIsZeroOnLevelGroundAndFollowsTheChassis) {
  const HeadGeometry g;
  EXPECT_NEAR(imageRollDeg(g, 0.0, 0.0, 0.4, -0.2), 0.0, 1e-9);
  // Independent check: two far points on a level line across the view, projected with the
  // chassis rolled; the line's angle on screen (counter-clockwise positive, y down).
  const robot::CameraModel cam = paperCamera();
  for (double rollDeg : {-5.0, 2.0, 4.0}) {
    for (double panDeg : {0.0, 30.0}) {
      const double roll = rollDeg * kRadPerDeg;
      const double pan = panDeg * kRadPerDeg;
      // Level frame <- body: Rx(roll); put the points in the level frame, map them to the body.
      vpRotationMatrix lRb(vpThetaUVector(roll, 0.0, 0.0));
      const vpHomogeneousMatrix bMl(vpTranslationVector(0, 0, 0), lRb.inverse());
      const double az = pan;
      const vpColVector c = point(50.0 * std::cos(az), 50.0 * std::sin(az), 1.3);
      const vpColVector side = point(-std::sin(az), std::cos(az), 0.0);  // level, across the view
      vpColVector a = c + side * 5.0;
      vpColVector b = c - side * 5.0;
      a[3] = 1.0;
      b[3] = 1.0;
      const Point2d pa = project(g, cam, bMl * a, pan, 0.0);  // a is on the left of the view
      const Point2d pb = project(g, cam, bMl * b, pan, 0.0);
      // In normalised coordinates (square pixels: the paper's cameras have px / py = 1.23 at
      // 640x480, but their 128x120 sign image has square pixels to 1 %).
      const double screenDeg =
          std::atan2(-(pb.y - pa.y) / cam.py, (pb.x - pa.x) / cam.px) * 180.0 / std::numbers::pi;
      EXPECT_NEAR(imageRollDeg(g, roll, 0.0, pan, 0.0), screenDeg, 0.05)
          << "roll " << rollDeg << " pan " << panDeg;
    }
  }
  EXPECT_GT(imageRollDeg(g, 2.0 * kRadPerDeg, 0.0, 0.0, 0.0),
            1.9);  // left side up: counter-clockwise
}

TEST(HeadGeometry, LineOfSightElevation) {
  const HeadGeometry g;
  const robot::CameraModel cam = paperCamera();
  EXPECT_NEAR(lineOfSightElevation(g, cam, cam.u0, cam.v0, 0.3, -10.0 * kRadPerDeg, 0.0, 0.0),
              -10.0 * kRadPerDeg, 1e-9);
  // Nose up by 3 degrees while looking ahead raises the line of sight by 3 degrees.
  EXPECT_NEAR(
      lineOfSightElevation(g, cam, cam.u0, cam.v0, 0.0, -10.0 * kRadPerDeg, 0.0, 3.0 * kRadPerDeg),
      -7.0 * kRadPerDeg, 1e-9);
  // A pixel below the centre looks further down.
  EXPECT_LT(lineOfSightElevation(g, cam, cam.u0, cam.v0 + 100.0, 0.0, 0.0, 0.0, 0.0), -0.09);
}

TEST(HeadGeometry, AnglesToBringCentreAPixel) {
  const HeadGeometry g;
  const robot::CameraModel cam = paperCamera();
  const vpColVector P = point(9.0, -1.5, 0.4);
  const double pan = 0.05;
  const double tilt = -0.05;
  const Point2d p = project(g, cam, P, pan, tilt);
  const auto [pan2, tilt2] = anglesToBring(g, cam, p.x, p.y, cam.u0, cam.v0, pan, tilt);
  const Point2d q = project(g, cam, P, pan2, tilt2);
  // The camera sits off both axes: a parallax of a few pixels at 9 m, far below the original
  // offset.
  EXPECT_GT(std::hypot(p.x - cam.u0, p.y - cam.v0), 100.0);
  EXPECT_LT(std::hypot(q.x - cam.u0, q.y - cam.v0), 25.0);
  // Applying it again from the new angles converges.
  const auto [pan3, tilt3] = anglesToBring(g, cam, q.x, q.y, cam.u0, cam.v0, pan2, tilt2);
  const Point2d r = project(g, cam, P, pan3, tilt3);
  EXPECT_LT(std::hypot(r.x - cam.u0, r.y - cam.v0), 2.0);
}

TEST(HeadGeometry, ValidateNamesTheField) {
  HeadGeometry g;
  g.mastZ = 12.0;
  try {
    g.validate();
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("mast_z"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsr::control
