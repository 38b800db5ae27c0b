// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/core/image.h"

#include <array>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr {
namespace {

TEST(GrayView, RejectsBadGeometryWithMessage) {
  std::array<std::uint8_t, 16> px{};
  EXPECT_THROW(GrayView(nullptr, 4, 4), InvalidArgument);
  try {
    GrayView(px.data(), 4, 4, 3);
    FAIL() << "stride smaller than width accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("stride 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(GrayView(px.data(), 0, 4), InvalidArgument);
}

TEST(GrayView, StrideAndCrop) {
  std::array<std::uint8_t, 24> px{};
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i);
  const GrayView v(px.data(), 5, 4, 6);  // one padding byte per row
  EXPECT_EQ(v.at(4, 3), 22);
  const GrayView c = v.crop(Rect{1, 2, 3, 2});
  EXPECT_EQ(c.at(0, 0), 13);
  EXPECT_EQ(c.at(2, 1), 21);
  EXPECT_THROW((void)v.crop(Rect{3, 0, 3, 1}), SizeError);
}

TEST(Rect, ContainsDoesNotWrapAroundForRectanglesFromFiles) {
  const Rect image{0, 0, 640, 480};
  EXPECT_TRUE(image.contains(Rect{600, 400, 40, 80}));
  EXPECT_FALSE(image.contains(Rect{600, 400, 41, 80}));
  EXPECT_FALSE(image.contains(Rect{2147483600, 0, 100, 100}));  // x + width beyond int
  EXPECT_FALSE(image.contains(Rect{0, 2147483647, 10, 2147483647}));
}

TEST(Rect, Intersect) {
  const Rect a{0, 0, 10, 10};
  EXPECT_EQ(a.intersect(Rect{5, 5, 10, 10}), (Rect{5, 5, 5, 5}));
  EXPECT_TRUE(a.intersect(Rect{20, 0, 3, 3}).empty());
  EXPECT_TRUE(a.contains(Rect{2, 2, 8, 8}));
  EXPECT_FALSE(a.contains(Rect{2, 2, 9, 8}));
}

}  // namespace
}  // namespace vsr
