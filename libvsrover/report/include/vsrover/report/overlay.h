// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Drawing on a colour copy of an image (tracker overlays: template box, peak cross, path).
///
/// \code
///   vsr::report::Overlay ov(vsr::view(frame), 4);       // 128x120 shown at 512x480
///   ov.rectangle(templateRect, vsr::report::colors::kGreen)
///     .cross(match.position, vsr::report::colors::kRed)
///     .text({2, 2}, "score 0.81", vsr::report::colors::kYellow)
///     .save("out/track_0042.png");
/// \endcode
///
/// Positions and sizes of shapes (points, rectangles, radii) are in source-image pixels, with
/// integer values at pixel centres; the overlay maps them through its scale. Line thickness,
/// cross half-size and font size are in output pixels, so they look the same at any scale.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report {

/// A colour picture to draw on; methods return *this for chaining. Drawing is antialiased and
/// clipped to the image.
class Overlay {
 public:
  static constexpr int kMaxScale = 64;  ///< Largest upscaling factor.

  /// A colour copy of \p image, each pixel a \p scale x \p scale block.
  /// \throws vsr::InvalidArgument for an empty image or a scale outside 1 .. kMaxScale.
  explicit Overlay(GrayView image, int scale = 1);
  explicit Overlay(const GrayImage& image, int scale = 1);
  explicit Overlay(const RgbImage& image, int scale = 1);

  /// A "+" of half-size \p halfSize output pixels centred on \p centre.
  Overlay& cross(Point2d centre, Rgb color, int halfSize = 6, int thickness = 1);
  /// The outline of the pixels covered by \p r (columns r.x .. r.right() - 1, likewise rows).
  Overlay& rectangle(const Rect& r, Rgb color, int thickness = 1);
  /// A circle of \p radius source pixels (> 0).
  Overlay& circle(Point2d centre, double radius, Rgb color, int thickness = 1);
  /// Segments joining \p points (closing the loop when \p closed); fewer than 2 points: nothing.
  Overlay& polyline(const std::vector<Point2d>& points, Rgb color, bool closed = false,
                    int thickness = 1);
  /// Text whose top-left corner is at source pixel \p topLeft, on a one-pixel dark shadow so it
  /// reads on any background. \p fontScale: OpenCV Hershey scale (0.5 is about 10 px high).
  Overlay& text(Point2d topLeft, const std::string& text, Rgb color, double fontScale = 0.5);

  /// Output pixel of source point \p p.
  [[nodiscard]] Point2d toPixel(Point2d p) const;
  [[nodiscard]] int scale() const { return scale_; }
  [[nodiscard]] const RgbImage& image() const { return image_; }
  /// Writes the picture as PNG (vsr::IoError naming the path on failure).
  void save(const std::filesystem::path& path) const;

 private:
  RgbImage image_;
  int scale_ = 1;
};

}  // namespace vsr::report
