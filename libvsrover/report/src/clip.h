// SPDX-License-Identifier: GPL-2.0-or-later
// Clipping segments and polygons to a rectangle in double precision, so that data far outside the
// axes never reaches OpenCV's integer drawing code.
#pragma once

#include <vector>

#include "vsrover/core/geometry.h"

namespace vsr::report::detail {

/// An axis-aligned box [x0, x1] x [y0, y1] in pixel coordinates.
struct Box {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;
};

/// Clips segment a-b to \p box (Liang-Barsky). Returns false when nothing is left; otherwise a
/// and b are moved onto the visible part and ta / tb (if not null) receive their parameters along
/// the original segment (0 = a, 1 = b).
bool clipSegment(Point2d& a, Point2d& b, const Box& box, double* ta = nullptr,
                 double* tb = nullptr);

/// Clips a polygon to \p box (Sutherland-Hodgman); empty when nothing is left.
std::vector<Point2d> clipPolygon(const std::vector<Point2d>& polygon, const Box& box);

}  // namespace vsr::report::detail
