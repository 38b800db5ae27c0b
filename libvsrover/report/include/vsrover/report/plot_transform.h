// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The map between a plot's data coordinates and its pixels.
#pragma once

#include "vsrover/core/geometry.h"

namespace vsr::report {

/// Maps data coordinates to pixel coordinates of a rendered plot and back.
///
/// Pixel coordinates are (column, row) with integer values at pixel centres. The axis box is
/// `area()`: data x = xMin() lies on column area().x and xMax() on column area().right() - 1;
/// data y = yMin() lies on row area().bottom() - 1 and yMax() on row area().y. On a log y axis
/// the rows are linear in log10(y).
class PlotTransform {
 public:
  PlotTransform() = default;
  /// \throws vsr::InvalidArgument for an area smaller than 2x2, reversed or non-finite ranges,
  /// or a log axis with yMin <= 0.
  PlotTransform(Rect area, double xMin, double xMax, double yMin, double yMax, bool logY);

  [[nodiscard]] Rect area() const { return area_; }
  [[nodiscard]] double xMin() const { return xMin_; }
  [[nodiscard]] double xMax() const { return xMax_; }
  [[nodiscard]] double yMin() const { return yMin_; }
  [[nodiscard]] double yMax() const { return yMax_; }
  [[nodiscard]] bool logY() const { return logY_; }

  /// Column of data x.
  [[nodiscard]] double column(double x) const;
  /// Row of data y. On a log axis y <= 0 has no row: the result is +infinity (below the axis).
  [[nodiscard]] double row(double y) const;
  /// Pixel of the data point (x, y).
  [[nodiscard]] Point2d toPixel(double x, double y) const { return Point2d{column(x), row(y)}; }
  /// Data point at a pixel.
  [[nodiscard]] Point2d toData(Point2d pixel) const;
  /// Whether data point (x, y) lies inside the axis ranges (inclusive).
  [[nodiscard]] bool inside(double x, double y) const;

 private:
  [[nodiscard]] double yScaled(double y) const;

  Rect area_{0, 0, 2, 2};
  double xMin_ = 0.0;
  double xMax_ = 1.0;
  double yMin_ = 0.0;
  double yMax_ = 1.0;
  bool logY_ = false;
};

}  // namespace vsr::report
