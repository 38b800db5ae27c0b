// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/overlay.h"

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

GrayImage flat(int w, int h, std::uint8_t v) {
  return GrayImage(w, h, v);
}

TEST(Overlay, CopiesAndUpscalesTheImage) {
  GrayImage g(16, 12, 40);
  g(3, 2) = 200;
  const Overlay ov(g, 4);
  ASSERT_EQ(ov.image().size(), (Size{64, 48}));
  for (int dy = 0; dy < 4; ++dy) {
    for (int dx = 0; dx < 4; ++dx) EXPECT_EQ(ov.image()(12 + dx, 8 + dy), (Rgb{200, 200, 200}));
  }
  EXPECT_EQ(ov.image()(11, 8), (Rgb{40, 40, 40}));
  EXPECT_DOUBLE_EQ(ov.toPixel({3, 2}).x, 13.5);  // centre of the 4x4 block 12..15
  EXPECT_THROW(Overlay(g, 0), InvalidArgument);
  EXPECT_THROW(Overlay(g, Overlay::kMaxScale + 1), InvalidArgument);
  EXPECT_THROW(Overlay(GrayImage{}), InvalidArgument);
}

TEST(Overlay, ShapesLandOnTheirSourcePixels) {
  const Rgb red{255, 0, 0};
  const Rgb green{0, 255, 0};
  Overlay ov(flat(32, 32, 0), 3);
  ov.cross({10, 10}, red, 5);
  const Point2d c = ov.toPixel({10, 10});
  EXPECT_GT(testing::pixelAt(ov.image(), {c.x + 4, c.y}).r, 150);
  EXPECT_GT(testing::pixelAt(ov.image(), {c.x, c.y - 4}).r, 150);
  EXPECT_EQ(testing::pixelAt(ov.image(), {c.x + 4, c.y + 4}), colors::kBlack);

  ov.rectangle(Rect{20, 2, 8, 6}, green);
  EXPECT_EQ(ov.image()(20 * 3, 2 * 3), green);           // top-left corner pixel
  EXPECT_EQ(ov.image()(28 * 3 - 1, 8 * 3 - 1), green);   // bottom-right corner pixel
  EXPECT_EQ(ov.image()(24 * 3, 5 * 3), colors::kBlack);  // inside untouched
  EXPECT_EQ(ov.image()(28 * 3, 5 * 3), colors::kBlack);  // just outside untouched

  ov.circle({16, 24}, 4, green);
  const Point2d cc = ov.toPixel({16, 24});
  EXPECT_GT(testing::pixelAt(ov.image(), {cc.x + 12, cc.y}).g, 100);
  EXPECT_EQ(testing::pixelAt(ov.image(), cc), colors::kBlack);

  ov.polyline({{2, 30}, {12, 30}}, red, false, 2);
  EXPECT_GT(testing::pixelAt(ov.image(), ov.toPixel({7, 30})).r, 150);

  const RgbImage before = ov.image();
  ov.text({1, 14}, "track", Rgb{255, 255, 0});
  int changed = 0;
  for (int y = 0; y < before.height(); ++y) {
    for (int x = 0; x < before.width(); ++x) changed += before(x, y) == ov.image()(x, y) ? 0 : 1;
  }
  EXPECT_GT(changed, 30);
  EXPECT_THROW(ov.circle({1, 1}, 0.0, red), InvalidArgument);
  EXPECT_THROW(ov.cross({1, 1}, red, 5, 0), InvalidArgument);
  // Drawing off the image is clipped, not an error.
  EXPECT_NO_THROW(ov.cross({-1e9, 5}, red).polyline({{-1e12, 0}, {1e12, 5}}, red));
}

TEST(Overlay, SavesAPng) {
  Overlay ov(flat(10, 8, 90), 2);
  ov.cross({4, 4}, colors::kRed);
  const auto path = testing::freshDir("overlay") / "o.png";
  ov.save(path);
  const RgbImage back = testing::readRgbPng(path);
  ASSERT_EQ(back.size(), ov.image().size());
  EXPECT_EQ(back(0, 0), (Rgb{90, 90, 90}));
  const Point2d c = ov.toPixel({4, 4});
  EXPECT_EQ(testing::pixelAt(back, c), testing::pixelAt(ov.image(), c));
}

}  // namespace
}  // namespace vsr::report
