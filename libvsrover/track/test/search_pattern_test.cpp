// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/search_pattern.h"

#include <cmath>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

TEST(SearchPattern, RingsExpandAroundTheCentreWithoutRepeats) {
  SearchPatternOptions o;
  o.rings = 3;
  const SearchPattern p(o);
  ASSERT_EQ(p.size(), 49);
  EXPECT_EQ(p.unitOffset(0), (Point2d{0.0, 0.0}));
  std::set<std::pair<int, int>> seen;
  int lastRing = 0;
  for (int k = 0; k < p.size(); ++k) {
    const Point2d u = p.unitOffset(k);
    const int x = static_cast<int>(u.x);
    const int y = static_cast<int>(u.y);
    const int ring = std::max(std::abs(x), std::abs(y));
    EXPECT_GE(ring, lastRing) << "index " << k;  // never goes back inwards
    EXPECT_LE(ring, 3);
    lastRing = ring;
    EXPECT_TRUE(seen.insert({x, y}).second) << "repeated point " << x << "," << y;
    if (k > 1) {  // consecutive points within a ring are neighbours
      const Point2d v = p.unitOffset(k - 1);
      const int rv = static_cast<int>(std::max(std::abs(v.x), std::abs(v.y)));
      if (rv == ring) {
        EXPECT_LE(std::max(std::abs(u.x - v.x), std::abs(u.y - v.y)), 1.0);
      }
    }
  }
  EXPECT_EQ(seen.size(), 49U);
  EXPECT_EQ(p.unitOffset(49), p.unitOffset(0));  // wraps round
}

TEST(SearchPattern, PixelOffsetsAndDwell) {
  SearchPatternOptions o;
  o.step = 0.5;
  o.dwellCycles = 3;
  const SearchPattern p(o);
  const Point2d first = p.pixelOffset(1, Size{640, 480});
  EXPECT_DOUBLE_EQ(first.x, 320.0);
  EXPECT_DOUBLE_EQ(first.y, 0.0);
  EXPECT_EQ(p.indexAt(0), 0);
  EXPECT_EQ(p.indexAt(2), 0);
  EXPECT_EQ(p.indexAt(3), 1);
  EXPECT_EQ(p.indexAt(7), 2);
}

TEST(SearchPattern, InvalidOptionsAreRefused) {
  SearchPatternOptions o;
  o.dwellCycles = 0;
  EXPECT_THROW(SearchPattern{o}, InvalidArgument);
  o = SearchPatternOptions{};
  o.step = 0.0;
  EXPECT_THROW(SearchPattern{o}, InvalidArgument);
}

}  // namespace
}  // namespace vsr
