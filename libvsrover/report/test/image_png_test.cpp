// SPDX-License-Identifier: GPL-2.0-or-later
#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"
#include "vsrover/report/png.h"
#include "vsrover/report/sign_image_png.h"

namespace vsr::report {
namespace {

GrayImage ramp(int w, int h) {
  GrayImage g(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g(x, y) = static_cast<std::uint8_t>((x * 7 + y * 13) % 256);
  }
  return g;
}

TEST(Png, GrayImagesAndViewsRoundTripExactly) {
  const auto dir = testing::freshDir("png");
  const GrayImage g = ramp(37, 23);
  saveGray(dir / "g.png", g);
  EXPECT_EQ(testing::pngChannels(dir / "g.png"), 1);
  const GrayImage back = testing::readGrayPng(dir / "g.png");
  ASSERT_EQ(back.size(), g.size());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) ASSERT_EQ(back(x, y), g(x, y)) << x << "," << y;
  }
  // A cropped view (row stride != width) is written as the crop.
  const Rect r{5, 3, 11, 9};
  saveGray(dir / "crop.png", view(g).crop(r));
  const GrayImage crop = testing::readGrayPng(dir / "crop.png");
  ASSERT_EQ(crop.size(), (Size{11, 9}));
  EXPECT_EQ(crop(0, 0), g(5, 3));
  EXPECT_EQ(crop(10, 8), g(15, 11));
}

TEST(Png, RgbImagesKeepTheirChannelOrder) {
  const auto dir = testing::freshDir("rgb");
  RgbImage img(4, 2, colors::kWhite);
  img(0, 0) = Rgb{255, 0, 0};
  img(1, 0) = Rgb{0, 255, 0};
  img(2, 0) = Rgb{0, 0, 255};
  img(3, 1) = Rgb{10, 20, 30};
  saveRgb(dir / "c.png", img);
  EXPECT_EQ(testing::pngChannels(dir / "c.png"), 3);
  const RgbImage back = testing::readRgbPng(dir / "c.png");
  ASSERT_EQ(back.size(), img.size());
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(back(x, y), img(x, y)) << x << "," << y;
  }
}

TEST(Png, WriteErrorsNameThePath) {
  const auto dir = testing::freshDir("pngerr");
  const GrayImage g = ramp(4, 4);
  saveGray(dir / "file.png", g);
  const auto bad = dir / "file.png" / "inside.png";  // a file is in the way
  try {
    saveGray(bad, g);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(saveGray(dir / "x.png", GrayView{}), InvalidArgument);
  EXPECT_THROW(saveRgb(dir / "x.png", RgbImage{}), InvalidArgument);
}

TEST(SignImagePng, SignsAreBlackAndWhiteWeakPixelsGreyUpscaledByBlocks) {
  const Size size{10, 6};
  SignImage s(size, true, SignImageInfo{Size{40, 24}, DogOptions{}, 1.0});
  s.setSign(1, 0, true);
  s.setSign(2, 0, true);
  s.setWeak(2, 0, true);
  s.setSign(9, 5, true);
  s.setWeak(4, 3, true);
  const GrayImage img = renderSignImage(s, 4);
  ASSERT_EQ(img.size(), (Size{40, 24}));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const std::uint8_t expected = s.weak(x, y)   ? kWeakGray
                                    : s.sign(x, y) ? kSignOneGray
                                                   : kSignZeroGray;
      for (int dy = 0; dy < 4; ++dy) {
        for (int dx = 0; dx < 4; ++dx)
          ASSERT_EQ(img(4 * x + dx, 4 * y + dy), expected) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(img(4 * 1, 0), kSignOneGray);
  EXPECT_EQ(img(4 * 2, 0), kWeakGray);
  EXPECT_EQ(img(4 * 4, 4 * 3), kWeakGray);
  EXPECT_EQ(img(0, 0), kSignZeroGray);

  // Without a weak mask there are only two levels.
  SignImage plain(size, false, SignImageInfo{size, DogOptions{}, 0.0});
  plain.setSign(3, 3, true);
  const GrayImage p = renderSignImage(plain, 1);
  EXPECT_EQ(p(3, 3), kSignOneGray);
  EXPECT_EQ(p(4, 3), kSignZeroGray);

  const auto dir = testing::freshDir("signs");
  saveSignImage(dir / "s.png", s, 3);
  EXPECT_EQ(testing::readGrayPng(dir / "s.png").size(), (Size{30, 18}));
  EXPECT_THROW((void)renderSignImage(s, 0), InvalidArgument);
  EXPECT_THROW((void)renderSignImage(s, kMaxSignScale + 1), InvalidArgument);
  EXPECT_THROW((void)renderSignImage(SignImage{}, 2), InvalidArgument);
}

}  // namespace
}  // namespace vsr::report
