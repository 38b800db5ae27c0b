// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Small value types for image geometry: sizes, integer rectangles, sub-pixel points.
#pragma once

#include <algorithm>
#include <string>

namespace vsr {

/// Width and height in pixels.
struct Size {
  int width = 0;   ///< Number of columns.
  int height = 0;  ///< Number of rows.

  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
  [[nodiscard]] long area() const { return static_cast<long>(width) * height; }
  friend bool operator==(const Size&, const Size&) = default;
};

/// Human-readable "WxH".
std::string toString(Size s);

/// Integer rectangle: columns [x, x + width), rows [y, y + height).
struct Rect {
  int x = 0;       ///< First column.
  int y = 0;       ///< First row.
  int width = 0;   ///< Number of columns.
  int height = 0;  ///< Number of rows.

  [[nodiscard]] bool empty() const { return width <= 0 || height <= 0; }
  [[nodiscard]] int right() const { return x + width; }    ///< One past the last column.
  [[nodiscard]] int bottom() const { return y + height; }  ///< One past the last row.
  [[nodiscard]] bool contains(int px, int py) const {
    return px >= x && px < right() && py >= y && py < bottom();
  }
  /// True when \p r lies entirely inside this rectangle. Ends are summed in 64 bits: a
  /// rectangle read from a file ([2147483600, 0, 100, 100]) must not wrap around into the image.
  [[nodiscard]] bool contains(const Rect& r) const {
    const auto end = [](int start, int size) { return static_cast<long long>(start) + size; };
    return r.x >= x && r.y >= y && end(r.x, r.width) <= end(x, width) &&
           end(r.y, r.height) <= end(y, height);
  }
  /// The common part of two rectangles (empty when they do not overlap).
  [[nodiscard]] Rect intersect(const Rect& r) const {
    const int x0 = std::max(x, r.x);
    const int y0 = std::max(y, r.y);
    const int x1 = std::min(right(), r.right());
    const int y1 = std::min(bottom(), r.bottom());
    if (x1 <= x0 || y1 <= y0) return Rect{x0, y0, 0, 0};
    return Rect{x0, y0, x1 - x0, y1 - y0};
  }
  friend bool operator==(const Rect&, const Rect&) = default;
};

/// Human-readable "x,y,WxH".
std::string toString(const Rect& r);

/// A point with sub-pixel coordinates (pixel centres at integer coordinates).
struct Point2d {
  double x = 0.0;  ///< Column coordinate.
  double y = 0.0;  ///< Row coordinate.
  friend bool operator==(const Point2d&, const Point2d&) = default;
};

}  // namespace vsr
