// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/rotate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "vsrover/core/error.h"

namespace vsr {

Point2d imageCentre(Size size) {
  return Point2d{(size.width - 1) / 2.0, (size.height - 1) / 2.0};
}

Point2d rotatePoint(Point2d p, double degrees, Point2d centre) {
  // Screen y points down, so counter-clockwise on screen is a negative angle in (x right, y down).
  const double a = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  const double dx = p.x - centre.x;
  const double dy = p.y - centre.y;
  return Point2d{centre.x + c * dx + s * dy, centre.y - s * dx + c * dy};
}

void rotateImage(const GrayView& src, double degrees, GrayImage& dst) {
  if (src.empty()) throw InvalidArgument("rotateImage: the input image is empty");
  if (!std::isfinite(degrees)) {
    throw InvalidArgument("rotateImage: angle " + std::to_string(degrees) + " is not finite");
  }
  const int w = src.width();
  const int h = src.height();
  dst.resize(w, h);
  const Point2d centre = imageCentre(src.size());
  // Inverse map: destination q samples the source at the rotation of q by -degrees.
  const double a = -degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  for (int y = 0; y < h; ++y) {
    std::uint8_t* out = dst.row(y);
    const double dy = y - centre.y;
    for (int x = 0; x < w; ++x) {
      const double dx = x - centre.x;
      double sx = centre.x + c * dx + s * dy;
      double sy = centre.y - s * dx + c * dy;
      sx = std::clamp(sx, 0.0, static_cast<double>(w - 1));
      sy = std::clamp(sy, 0.0, static_cast<double>(h - 1));
      const int x0 = std::min(static_cast<int>(sx), w - 2 < 0 ? 0 : w - 2);
      const int y0 = std::min(static_cast<int>(sy), h - 2 < 0 ? 0 : h - 2);
      const int x1 = std::min(x0 + 1, w - 1);
      const int y1 = std::min(y0 + 1, h - 1);
      const double fx = sx - x0;
      const double fy = sy - y0;
      const double top = src.at(x0, y0) * (1.0 - fx) + src.at(x1, y0) * fx;
      const double bottom = src.at(x0, y1) * (1.0 - fx) + src.at(x1, y1) * fx;
      const double v = top * (1.0 - fy) + bottom * fy;
      out[x] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    }
  }
}

}  // namespace vsr
