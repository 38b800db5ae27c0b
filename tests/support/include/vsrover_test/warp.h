// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Semi-real test data: a real texture moved by a known motion and degraded by known amounts.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace vsr::test {

/// A similarity motion of image content about a centre point, plus photometric changes.
struct Motion {
  double dx = 0.0;       ///< Shift right, pixels.
  double dy = 0.0;       ///< Shift down, pixels.
  double rollDeg = 0.0;  ///< Rotation about (cx, cy), degrees, counter-clockwise on screen.
  double scale = 1.0;    ///< Magnification about (cx, cy).
  double cx = 0.0;       ///< Centre of rotation and scale (source pixels).
  double cy = 0.0;
  double gain = 1.0;  ///< Output = gain * I + offset ...
  double offset = 0.0;
  double noiseSigma = 0.0;  ///< ... + Gaussian noise (grey levels), then clamped to 0..255.
  int jpegQuality = 0;      ///< > 0: round-trip through JPEG at this quality.
  std::uint64_t seed = 1;   ///< Noise seed.
};

/// Where the source point (x, y) lands under the geometric part of \p m.
cv::Point2d apply(const Motion& m, cv::Point2d p);

/// Renders \p src moved by \p m (bicubic resampling, border replicated) at the same size.
cv::Mat warp(const cv::Mat& src, const Motion& m);

}  // namespace vsr::test
