// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/control/head_geometry.h"

#include <cmath>
#include <numbers>
#include <string>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include "option_checks.h"

#include "vsrover/core/error.h"

namespace vsr::control {
namespace {

vpRotationMatrix rotX(double a) {
  vpRotationMatrix r;
  const double c = std::cos(a), s = std::sin(a);
  r[1][1] = c;
  r[1][2] = -s;
  r[2][1] = s;
  r[2][2] = c;
  return r;
}

vpRotationMatrix rotY(double a) {
  vpRotationMatrix r;
  const double c = std::cos(a), s = std::sin(a);
  r[0][0] = c;
  r[0][2] = s;
  r[2][0] = -s;
  r[2][2] = c;
  return r;
}

vpRotationMatrix rotZ(double a) {
  vpRotationMatrix r;
  const double c = std::cos(a), s = std::sin(a);
  r[0][0] = c;
  r[0][1] = -s;
  r[1][0] = s;
  r[1][1] = c;
  return r;
}

// Rotation of the body relative to a level, heading-aligned frame: Ry(-pitch) Rx(roll).
vpRotationMatrix attitude(double roll, double pitch) {
  return rotY(-pitch) * rotX(roll);
}

void checkOffset(const char* field, double v) {
  detail::inRange("head geometry", field, v, -5.0, 5.0);
}

}  // namespace

void HeadGeometry::validate() const {
  checkOffset("mast_x", mastX);
  checkOffset("mast_y", mastY);
  checkOffset("mast_z", mastZ);
  checkOffset("camera_forward", cameraForward);
  checkOffset("camera_left", cameraLeft);
  checkOffset("camera_up", cameraUp);
}

vpHomogeneousMatrix HeadGeometry::hMc() const {
  vpRotationMatrix r;  // columns: camera axes in the head frame
  r[0][0] = 0.0;
  r[1][0] = -1.0;
  r[2][0] = 0.0;  // x_c = -y_h
  r[0][1] = 0.0;
  r[1][1] = 0.0;
  r[2][1] = -1.0;  // y_c = -z_h
  r[0][2] = 1.0;
  r[1][2] = 0.0;
  r[2][2] = 0.0;  // z_c = x_h
  return vpHomogeneousMatrix(vpTranslationVector(cameraForward, cameraLeft, cameraUp), r);
}

vpHomogeneousMatrix HeadGeometry::bMh(double pan, double tilt) const {
  return vpHomogeneousMatrix(vpTranslationVector(mastX, mastY, mastZ), rotZ(pan) * rotY(-tilt));
}

vpHomogeneousMatrix HeadGeometry::bMc(double pan, double tilt) const {
  return bMh(pan, tilt) * hMc();
}

vpVelocityTwistMatrix HeadGeometry::cVe() const {
  return vpVelocityTwistMatrix(hMc().inverse());
}

vpMatrix HeadGeometry::eJe(double tilt) {
  // Both axes pass through the head origin: no linear part. Angular velocity in the head frame:
  // pan rate about the body z axis, seen from the tilted head: (sin tilt, 0, cos tilt); tilt
  // rate about -y_h (bMh = ... Ry(-tilt)).
  vpMatrix j(6, 2, 0.0);
  j[3][0] = std::sin(tilt);
  j[5][0] = std::cos(tilt);
  j[4][1] = -1.0;
  return j;
}

double imageRollDeg(const HeadGeometry& g, double roll, double pitch, double pan, double tilt) {
  // Camera axes in a level frame; the image roll is the lean of the world's vertical seen in
  // the image: the camera x axis dipping (right side down) turns the content counter-clockwise.
  const vpRotationMatrix lRc = attitude(roll, pitch) * g.bMc(pan, tilt).getRotationMatrix();
  const double xz = lRc[2][0];  // vertical component of the camera x axis
  const double yz = lRc[2][1];  // vertical component of the camera y axis (down)
  return std::atan2(-xz, -yz) * 180.0 / std::numbers::pi;
}

double lineOfSightElevation(const HeadGeometry& g, const robot::CameraModel& cam, double u,
                            double v, double pan, double tilt, double roll, double pitch) {
  const vpRotationMatrix lRc = attitude(roll, pitch) * g.bMc(pan, tilt).getRotationMatrix();
  const double rx = (u - cam.u0) / cam.px;
  const double ry = (v - cam.v0) / cam.py;
  const double n = std::sqrt(rx * rx + ry * ry + 1.0);
  const double z = (lRc[2][0] * rx + lRc[2][1] * ry + lRc[2][2]) / n;
  return std::asin(std::clamp(z, -1.0, 1.0));
}

double bodyBearing(const HeadGeometry& g, double mastBearing, double horizontalRange) {
  if (!(horizontalRange > 0.0)) return mastBearing;
  return std::atan2(g.mastY + horizontalRange * std::sin(mastBearing),
                    g.mastX + horizontalRange * std::cos(mastBearing));
}

std::pair<double, double> anglesToBring(const HeadGeometry& g, const robot::CameraModel& cam,
                                        double u, double v, double uc, double vc, double pan,
                                        double tilt) {
  const vpRotationMatrix bRc = g.bMc(pan, tilt).getRotationMatrix();
  const double rx = (u - cam.u0) / cam.px;
  const double ry = (v - cam.v0) / cam.py;
  const double bx = bRc[0][0] * rx + bRc[0][1] * ry + bRc[0][2];
  const double by = bRc[1][0] * rx + bRc[1][1] * ry + bRc[1][2];
  const double bz = bRc[2][0] * rx + bRc[2][1] * ry + bRc[2][2];
  const double az = std::atan2(by, bx);
  const double el = std::atan2(bz, std::hypot(bx, by));
  // Pixel (uc, vc) looks atan((uc - u0) / px) right of and atan((vc - v0) / py) below the axis.
  return {az + std::atan((uc - cam.u0) / cam.px), el + std::atan((vc - cam.v0) / cam.py)};
}

}  // namespace vsr::control
