// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/search_pattern.h"

#include <cmath>

namespace vsr {

SearchPattern::SearchPattern(const SearchPatternOptions& options) : options_(options) {
  options_.validate();
}

int SearchPattern::size() const {
  return (2 * options_.rings + 1) * (2 * options_.rings + 1);
}

Point2d SearchPattern::unitOffset(int index) const {
  const int n = size();
  int k = ((index % n) + n) % n;
  if (k == 0) return {0.0, 0.0};
  // Ring r holds indices (2r-1)^2 .. (2r+1)^2 - 1.
  int r = 1;
  while ((2 * r + 1) * (2 * r + 1) <= k) ++r;
  int t = k - (2 * r - 1) * (2 * r - 1);  // 0 .. 8r - 1 along the ring
  // Start at (r, 0) and go up (y decreasing), then left, down, right.
  int x = r;
  int y = 0;
  const int legs[5][3] = {{0, -1, r}, {-1, 0, 2 * r}, {0, 1, 2 * r}, {1, 0, 2 * r}, {0, -1, r - 1}};
  for (const auto& leg : legs) {
    const int steps = t < leg[2] ? t : leg[2];
    x += leg[0] * steps;
    y += leg[1] * steps;
    t -= steps;
    if (t == 0) break;
  }
  return {static_cast<double>(x), static_cast<double>(y)};
}

Point2d SearchPattern::pixelOffset(int index, Size imageSize) const {
  const Point2d u = unitOffset(index);
  return {u.x * options_.step * imageSize.width, u.y * options_.step * imageSize.height};
}

int SearchPattern::indexAt(long cycles) const {
  if (cycles < 0) return 0;
  return static_cast<int>((cycles / options_.dwellCycles) % size());
}

}  // namespace vsr
