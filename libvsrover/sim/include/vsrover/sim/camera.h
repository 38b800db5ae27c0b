// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Pinhole cameras of the simulated stereo head.
///
/// Camera frame as in ViSP: x to the right in the image, y down, z along the optical axis. A
/// point (X, Y, Z) in the camera frame lands on pixel u = u0 + px X / Z, v = v0 + py Y / Z
/// (vpMeterPixelConversion without distortion); pixel centres are at integer coordinates.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <visp3/core/vpCameraParameters.h>

#include "vsrover/core/geometry.h"

namespace vsr::sim {

/// Image size and intrinsic parameters of an ideal (distortion-free) camera.
struct CameraIntrinsics {
  int width = 640;   ///< Columns.
  int height = 480;  ///< Rows.
  double px = 0.0;   ///< Focal length in pixel widths.
  double py = 0.0;   ///< Focal length in pixel heights.
  double u0 = 0.0;   ///< Principal point column.
  double v0 = 0.0;   ///< Principal point row.

  /// The camera whose image, width x height pixels, spans \p hfovDeg x \p vfovDeg: the outer
  /// pixel edges (-0.5 and width - 0.5) are at +-hfov/2 and the principal point is the image
  /// centre ((width - 1) / 2, (height - 1) / 2).
  /// \throws vsr::InvalidArgument for sizes < 8 or fields of view outside (1, 170) degrees.
  static CameraIntrinsics fromFov(int width, int height, double hfovDeg, double vfovDeg);

  /// The same camera as ViSP parameters (perspective projection without distortion).
  [[nodiscard]] vpCameraParameters visp() const;
  /// Pixel of camera-frame point \p p; std::nullopt when p is not in front (Z <= 0).
  [[nodiscard]] std::optional<Point2d> project(const Eigen::Vector3d& p) const;
  /// Whether pixel coordinates lie inside the image (edges at -0.5 and size - 0.5).
  [[nodiscard]] bool inImage(const Point2d& pixel) const;
  /// The camera-frame ray (Z = 1) through a pixel.
  [[nodiscard]] Eigen::Vector3d ray(const Point2d& pixel) const;
  /// Image size.
  [[nodiscard]] Size size() const { return Size{width, height}; }
};

}  // namespace vsr::sim
