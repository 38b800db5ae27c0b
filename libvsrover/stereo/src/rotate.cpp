// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/rotate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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
  // Inverse map: destination q samples the source at the rotation of q by -degrees:
  //   sx = cx + c (x - cx) + s (y - cy),  sy = cy - s (x - cx) + c (y - cy),
  // stepped along each row in 16.16 fixed point; bilinear weights in 8 bits.
  const double a = -degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a);
  const double s = std::sin(a);
  constexpr double kOne = 65536.0;
  const auto stepX = static_cast<std::int64_t>(std::llround(c * kOne));
  const auto stepY = static_cast<std::int64_t>(std::llround(-s * kOne));
  const std::int64_t maxX = static_cast<std::int64_t>(w - 1) << 16;
  const std::int64_t maxY = static_cast<std::int64_t>(h - 1) << 16;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* out = dst.row(y);
    const double dy = y - centre.y;
    auto fx = static_cast<std::int64_t>(std::llround((centre.x - c * centre.x + s * dy) * kOne));
    auto fy = static_cast<std::int64_t>(std::llround((centre.y + s * centre.x + c * dy) * kOne));
    for (int x = 0; x < w; ++x, fx += stepX, fy += stepY) {
      // Border replication: clamp the sample point into the image.
      const std::int64_t px = std::clamp<std::int64_t>(fx, 0, maxX);
      const std::int64_t py = std::clamp<std::int64_t>(fy, 0, maxY);
      const auto x0 = static_cast<int>(px >> 16);
      const auto y0 = static_cast<int>(py >> 16);
      const auto wx = static_cast<std::uint32_t>((px >> 8) & 0xFF);
      const auto wy = static_cast<std::uint32_t>((py >> 8) & 0xFF);
      const int x1 = x0 + 1 < w ? x0 + 1 : x0;
      const std::uint8_t* r0 = src.row(y0);
      const std::uint8_t* r1 = src.row(y0 + 1 < h ? y0 + 1 : y0);
      const std::uint32_t top = r0[x0] * (256U - wx) + r0[x1] * wx;
      const std::uint32_t bottom = r1[x0] * (256U - wx) + r1[x1] * wx;
      out[x] = static_cast<std::uint8_t>((top * (256U - wy) + bottom * wy + 32768U) >> 16);
    }
  }
}

}  // namespace vsr
