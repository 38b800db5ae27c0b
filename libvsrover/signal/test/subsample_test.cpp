// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/subsample.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/random_image.h"

namespace vsr {
namespace {

using test::randomImage;

// Reference: exact area average in floating point (fractional coverage at the edges).
double areaMean(const GrayImage& src, int outW, int outH, int u, int v) {
  const double sx = static_cast<double>(src.width()) / outW;
  const double sy = static_cast<double>(src.height()) / outH;
  double sum = 0.0;
  for (int y = 0; y < src.height(); ++y) {
    const double wy = std::max(0.0, std::min(y + 1.0, (v + 1) * sy) - std::max<double>(y, v * sy));
    if (wy <= 0.0) continue;
    for (int x = 0; x < src.width(); ++x) {
      const double wx =
          std::max(0.0, std::min(x + 1.0, (u + 1) * sx) - std::max<double>(x, u * sx));
      sum += wx * wy * src(x, y);
    }
  }
  return sum / (sx * sy);
}

TEST(SubsampleArea, IntegerRatioIsRoundedBlockMean) {
  const GrayImage src = randomImage(640, 480, 7);
  GrayImage dst;
  subsampleArea(view(src), Size{128, 120}, dst);
  ASSERT_EQ(dst.size(), (Size{128, 120}));
  for (int v = 0; v < 120; v += 7) {
    for (int u = 0; u < 128; u += 5) {
      int sum = 0;
      for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 5; ++i) sum += src(5 * u + i, 4 * v + j);
      }
      EXPECT_EQ(dst(u, v), (sum + 10) / 20) << "at " << u << "," << v;
    }
  }
}

TEST(SubsampleArea, FractionalRatioMatchesExactAreaMean) {
  const GrayImage src = randomImage(101, 77, 3);
  GrayImage dst;
  subsampleArea(view(src), Size{30, 20}, dst);
  for (int v = 0; v < 20; ++v) {
    for (int u = 0; u < 30; ++u) {
      EXPECT_NEAR(dst(u, v), areaMean(src, 30, 20, u, v), 0.5 + 1e-9) << u << "," << v;
    }
  }
}

TEST(SubsampleArea, HonoursRowStride) {
  const GrayImage padded = randomImage(50, 20, 11);
  const GrayView roi(padded.data(), 40, 20, 50);  // 40 columns of a 50-wide buffer
  GrayImage dst;
  subsampleArea(roi, Size{10, 5}, dst);
  EXPECT_NEAR(dst(9, 4),
              areaMean(
                  [&] {
                    GrayImage c(40, 20);
                    for (int y = 0; y < 20; ++y) {
                      for (int x = 0; x < 40; ++x) c(x, y) = padded(x, y);
                    }
                    return c;
                  }(),
                  10, 5, 9, 4),
              0.5 + 1e-9);
}

TEST(SubsampleArea, RefusesLargerOrEmptyOutputNamingSizes) {
  const GrayImage src = randomImage(64, 48, 1);
  GrayImage dst;
  try {
    subsampleArea(view(src), Size{128, 120}, dst);
    FAIL() << "upsampling accepted";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("64x48"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("128x120"), std::string::npos) << e.what();
  }
  EXPECT_THROW(subsampleArea(view(src), Size{0, 10}, dst), SizeError);
}

}  // namespace
}  // namespace vsr
