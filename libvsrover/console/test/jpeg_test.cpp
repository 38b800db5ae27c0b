// SPDX-License-Identifier: GPL-2.0-or-later
// The template window cut from a downlinked JPEG: a whole image gives the window, a truncated
// one (which OpenCV alone would decode, grey below the cut) gives none.
#include "jpeg.h"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/core/image.h"

namespace vsr::console::detail {
namespace {

// A 160x120 image with texture everywhere, so its JPEG has a long scan.
GrayImage textured() {
  GrayImage img(160, 120);
  std::uint32_t state = 12345;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      state = state * 1664525U + 1013904223U;
      img(x, y) = static_cast<std::uint8_t>((x * 3 + y * 2 + static_cast<int>(state >> 27)) & 0xFF);
    }
  }
  return img;
}

TEST(CropJpeg, AWholeImageGivesTheWindow) {
  const std::string jpeg = encodeJpeg(textured(), 90);
  ASSERT_GT(jpeg.size(), 1000U);
  const std::string window = cropJpeg(jpeg, 80.0, 60.0, 32, 30);
  ASSERT_GE(window.size(), 2U);
  EXPECT_EQ(static_cast<std::uint8_t>(window[0]), 0xFF);  // a JPEG: SOI
  EXPECT_EQ(static_cast<std::uint8_t>(window[1]), 0xD8);
  EXPECT_TRUE(cropJpeg(jpeg, 1000.0, 1000.0, 32, 30).empty());  // the window misses the image
}

TEST(CropJpeg, ATruncatedOrEmptyImageGivesNoWindow) {
  const std::string jpeg = encodeJpeg(textured(), 90);
  EXPECT_TRUE(cropJpeg(jpeg.substr(0, jpeg.size() / 2), 80.0, 60.0, 32, 30).empty());
  EXPECT_TRUE(cropJpeg(std::string(), 80.0, 60.0, 32, 30).empty());
  EXPECT_TRUE(cropJpeg("not a JPEG", 80.0, 60.0, 32, 30).empty());
}

}  // namespace
}  // namespace vsr::console::detail
