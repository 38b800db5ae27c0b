// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/sim/camera.h"

#include <cmath>
#include <numbers>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/core/units.h"

namespace vsr::sim {

CameraIntrinsics CameraIntrinsics::fromFov(int width, int height, double hfovDeg, double vfovDeg) {
  if (width < 8 || height < 8 || width > 8192 || height > 8192) {
    throw InvalidArgument("camera image size " + toString(Size{width, height}) +
                          " must be between 8x8 and 8192x8192");
  }
  if (!(hfovDeg > 1.0 && hfovDeg < 170.0) || !(vfovDeg > 1.0 && vfovDeg < 170.0)) {
    throw InvalidArgument("camera field of view " + formatNumber(hfovDeg) + " x " +
                          formatNumber(vfovDeg) + " deg must be within (1, 170) degrees");
  }
  CameraIntrinsics c;
  c.width = width;
  c.height = height;
  c.px = (width / 2.0) / std::tan(hfovDeg * kRadPerDeg / 2.0);
  c.py = (height / 2.0) / std::tan(vfovDeg * kRadPerDeg / 2.0);
  c.u0 = (width - 1) / 2.0;
  c.v0 = (height - 1) / 2.0;
  return c;
}

vpCameraParameters CameraIntrinsics::visp() const {
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(px, py, u0, v0);
  return cam;
}

std::optional<Point2d> CameraIntrinsics::project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 0.0)) return std::nullopt;
  return Point2d{u0 + px * p.x() / p.z(), v0 + py * p.y() / p.z()};
}

bool CameraIntrinsics::inImage(const Point2d& pixel) const {
  return pixel.x >= -0.5 && pixel.y >= -0.5 && pixel.x < width - 0.5 && pixel.y < height - 0.5;
}

Eigen::Vector3d CameraIntrinsics::ray(const Point2d& pixel) const {
  return Eigen::Vector3d((pixel.x - u0) / px, (pixel.y - v0) / py, 1.0);
}

}  // namespace vsr::sim
