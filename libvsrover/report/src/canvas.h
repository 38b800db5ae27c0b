// SPDX-License-Identifier: GPL-2.0-or-later
// Private drawing helpers over OpenCV: antialiased, sub-pixel, clipped primitives and text on an
// RGB-ordered CV_8UC3 matrix. Not part of the public API (no OpenCV in public headers).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "clip.h"

#include "vsrover/core/geometry.h"
#include "vsrover/report/palette.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report::detail {

/// A Hershey-simplex font size.
struct Font {
  double scale = 0.5;
  int thickness = 1;
};

inline constexpr Font kTickFont{0.45, 1};
inline constexpr Font kLabelFont{0.55, 1};
inline constexpr Font kTitleFont{0.7, 2};
inline constexpr Font kNoteFont{0.42, 1};

/// The colour of titles, labels and tick text in every figure.
inline constexpr Rgb kTextColour{35, 35, 35};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kCenter, kBottom };

/// Width and height (ascent + descent) of \p text in pixels.
Size textSize(const std::string& text, Font font);

/// A matrix header over an RgbImage's pixels (no copy; RGB channel order).
cv::Mat asMat(RgbImage& image);
/// A copy of an RGB-ordered CV_8UC3 matrix.
RgbImage toRgbImage(const cv::Mat& rgb);

/// Drawing on an RGB CV_8UC3 matrix (which may be a region of a larger one; drawing is clipped
/// to it). Coordinates are pixel coordinates of that matrix, integer values at pixel centres.
class Canvas {
 public:
  explicit Canvas(cv::Mat rgb);

  [[nodiscard]] cv::Mat& mat() { return mat_; }
  [[nodiscard]] int width() const { return mat_.cols; }
  [[nodiscard]] int height() const { return mat_.rows; }

  void fill(Rgb color);
  void fillRect(const Rect& r, Rgb color, double alpha = 1.0);
  /// Outline drawn on the pixels of \p r's border (inside r).
  void rectOutline(const Rect& r, Rgb color, int thickness = 1);
  void line(Point2d a, Point2d b, Rgb color, int thickness = 1);
  /// Joined segments with a dash pattern continuous along the path.
  void polyline(const std::vector<Point2d>& points, Rgb color, int thickness, Dash dash,
                bool closed = false);
  void circle(Point2d centre, double radius, Rgb color, int thickness);  // thickness < 0: filled
  void marker(Point2d centre, Marker marker, int radius, Rgb color);
  /// A filled polygon blended with \p alpha.
  void fillPolygon(const std::vector<Point2d>& polygon, Rgb color, double alpha);
  /// Text placed by its bounding box relative to \p anchor.
  void text(const std::string& s, Point2d anchor, Font font, Rgb color, HAlign h = HAlign::kLeft,
            VAlign v = VAlign::kTop);
  /// Text rotated 90 degrees counter-clockwise (reading upwards), centred on \p centre.
  void verticalText(const std::string& s, Point2d centre, Font font, Rgb color);

 private:
  void segment(Point2d a, Point2d b, const cv::Scalar& color, int thickness);
  void blendMask(const cv::Mat& mask, cv::Point topLeft, Rgb color, double alpha);
  [[nodiscard]] Box clipBox(double margin) const;

  cv::Mat mat_;
};

}  // namespace vsr::report::detail
