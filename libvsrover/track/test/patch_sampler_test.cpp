// SPDX-License-Identifier: GPL-2.0-or-later
#include "patch_sampler.h"

#include <cmath>

#include <gtest/gtest.h>

#include "scene.h"

#include "vsrover/correlate/correlator.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr::detail {
namespace {

// Mean pixel index over the centre-coordinate interval [a, b] (pixel k covers [k - 0.5, k + 0.5)).
double meanIndex(double a, double b) {
  double sum = 0.0;
  for (int k = static_cast<int>(std::floor(a + 0.5)); k <= static_cast<int>(std::floor(b + 0.5));
       ++k) {
    const double lo = std::max(a, k - 0.5);
    const double hi = std::min(b, k + 0.5);
    if (hi > lo) sum += k * (hi - lo);
  }
  return sum / (b - a);
}

// The level of \p fe's sign image over a 640x480 camera frame (5x4 camera pixels per sign
// pixel) with its DoG and a 32x32 template, no weak mask.
LevelGeometry fullFrameLevel(const SignFrontEnd& fe) {
  LevelGeometry g;
  g.pixelX = 5.0;
  g.pixelY = 4.0;
  g.dog = fe.options().dog;
  g.templateSize = Size{32, 32};
  return g;
}

TEST(PatchSource, BoxMeansAreExactForAlignedAndFractionalBoxes) {
  // A ramp: pixel (x, y) = x + 2 y. The mean over any box inside is the ramp at its centre.
  GrayImage g(40, 30);
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) g(x, y) = static_cast<std::uint8_t>(x + 2 * y);
  }
  PatchSource src;
  src.capture(view(g), Rect{0, 0, 40, 30});
  EXPECT_NEAR(src.boxMean(10.0, 10.0, 5.0, 4.0), 10.0 + 20.0, 1e-9);
  EXPECT_NEAR(src.boxMean(12.3, 7.6, 3.7, 2.2),
              meanIndex(12.3 - 1.85, 12.3 + 1.85) + 2 * meanIndex(7.6 - 1.1, 7.6 + 1.1), 1e-9);
  EXPECT_NEAR(src.boxMean(20.5, 3.0, 2.0, 1.0), 20.5 + 6.0, 1e-9);  // symmetric: the centre
  // A box smaller than a pixel interpolates linearly.
  EXPECT_NEAR(src.boxMean(5.25, 3.5, 0.2, 0.2), 5.25 + 7.0, 1e-9);
  // A crop keeps camera coordinates.
  PatchSource crop;
  crop.capture(view(g), Rect{10, 5, 20, 20});
  EXPECT_NEAR(crop.boxMean(20.0, 12.0, 3.0, 3.0), 20.0 + 24.0, 1e-9);
  // Outside the patch: the edge pixel.
  EXPECT_NEAR(crop.boxMean(-50.0, 12.0, 1.0, 1.0), 10.0 + 24.0, 1e-9);
  EXPECT_THROW(crop.capture(view(g), Rect{100, 100, 5, 5}), SizeError);
}

TEST(PatchSource, GridMeansEqualBoxMeans) {
  const cv::Mat frame = test::sceneFrame("moon.png");
  PatchSource src;
  src.capture(view(frame), Rect{100, 80, 300, 260});
  GrayImage out(20, 15);
  ASSERT_TRUE(src.gridMeans(180.3, 150.7, 3.3, 2.6, 20, 15, out.data(), 20));
  int maxDiff = 0;
  for (int j = 0; j < 15; ++j) {
    for (int i = 0; i < 20; ++i) {
      const double m = src.boxMean(180.3 + i * 3.3, 150.7 + j * 2.6, 3.3, 2.6);
      maxDiff = std::max(maxDiff, std::abs(static_cast<int>(std::lround(m)) - out(i, j)));
    }
  }
  EXPECT_LE(maxDiff, 1);  // rounding of the last bit only
  EXPECT_FALSE(src.gridMeans(50.0, 150.0, 3.3, 2.6, 20, 15, out.data(), 20));   // leaves the patch
  EXPECT_FALSE(src.gridMeans(180.0, 150.0, 0.5, 0.5, 20, 15, out.data(), 20));  // sub-pixel boxes
}

TEST(PatchSource, TemplateFromTheSubsampledImageEqualsTheFrontEndsCut) {
  const cv::Mat frame = test::sceneFrame("grass.png");
  SignFrontEnd fe;
  const SignImage signs = fe.process(view(frame));
  PatchSource src;  // the 128x120 image, 5x4 camera pixels per pixel
  src.capture(view(fe.subsampled()), Rect{0, 0, 128, 120}, 5.0, 4.0);
  LevelGeometry g;
  g.pixelX = 5.0;
  g.pixelY = 4.0;
  g.templateSize = Size{32, 32};
  BuildScratch scratch;
  const SignTemplate built =
      buildTemplate(src, signs.toSource({70.0, 55.0}), 1.0, 0.0, g, signs, scratch);
  const SignTemplate cut = SignTemplate::cut(signs, 70, 55);
  int differ = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) differ += built.sign(x, y) != cut.sign(x, y) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0);
}

TEST(PatchSource, TemplateAtAPixelCentreEqualsTheFrontEndsCut) {
  const cv::Mat frame = test::sceneFrame("gravel.png");
  SignFrontEnd fe;
  const SignImage signs = fe.process(view(frame));
  ASSERT_EQ(signs.size(), (Size{128, 120}));
  PatchSource src;
  src.capture(view(frame), Rect{0, 0, frame.cols, frame.rows});
  LevelGeometry g = fullFrameLevel(fe);
  g.weakThreshold = fe.options().weakThreshold;
  BuildScratch scratch;
  for (const auto& [u, v] : {std::pair{64, 60}, std::pair{40, 33}, std::pair{90, 85}}) {
    const Point2d centre = signs.toSource({static_cast<double>(u), static_cast<double>(v)});
    const SignTemplate built = buildTemplate(src, centre, 1.0, 0.0, g, signs, scratch);
    const SignTemplate cut = SignTemplate::cut(signs, u, v);
    int differ = 0;
    int weakDiffer = 0;
    for (int y = 0; y < 32; ++y) {
      for (int x = 0; x < 32; ++x) {
        differ += built.sign(x, y) != cut.sign(x, y) ? 1 : 0;
        weakDiffer += built.weak(x, y) != cut.weak(x, y) ? 1 : 0;
      }
    }
    EXPECT_EQ(differ, 0) << "anchor " << u << "," << v;
    EXPECT_EQ(weakDiffer, 0) << "anchor " << u << "," << v;
  }
}

struct WarpCase {
  double rollDeg;
  double scale;
};

class RolledScaledTemplate : public ::testing::TestWithParam<WarpCase> {};

TEST_P(RolledScaledTemplate, MatchesTheWarpedImageAtTheTruePoint) {
  const WarpCase wc = GetParam();
  const cv::Mat frame = test::sceneFrame("grass.png");
  const Point2d c{331.0, 236.0};
  test::Motion m;
  m.rollDeg = wc.rollDeg;
  m.scale = wc.scale;
  m.cx = c.x;
  m.cy = c.y;
  m.dx = 7.0;
  m.dy = -5.0;
  const cv::Mat moved = test::warp(frame, m);
  const Point2d truth{c.x + m.dx, c.y + m.dy};

  SignFrontEnd fe;
  const SignImage signs = fe.process(view(moved));
  PatchSource src;
  src.capture(view(frame), Rect{0, 0, frame.cols, frame.rows});
  const LevelGeometry g = fullFrameLevel(fe);
  BuildScratch scratch;
  Correlator correlator;
  const SignTemplate warped = buildTemplate(src, c, wc.scale, wc.rollDeg, g, signs, scratch);
  const SignTemplate plain = buildTemplate(src, c, 1.0, 0.0, g, signs, scratch);
  const Match mw = correlator.search(warped, signs);
  const Match mp = correlator.search(plain, signs);
  const Point2d found = signs.toSource(mw.position);
  EXPECT_LT(std::hypot(found.x - truth.x, found.y - truth.y), 1.5)
      << "found " << found.x << "," << found.y;
  EXPECT_GT(mw.normalizedScore(), 0.85);
  EXPECT_GT(mw.normalizedScore(), mp.normalizedScore() + 0.05)
      << "warped " << mw.normalizedScore() << " plain " << mp.normalizedScore();
}

INSTANTIATE_TEST_SUITE_P(Track, RolledScaledTemplate,
                         ::testing::Values(WarpCase{8.0, 1.0}, WarpCase{-6.0, 1.0},
                                           WarpCase{0.0, 1.5}, WarpCase{0.0, 0.75},
                                           WarpCase{5.0, 2.0}));

}  // namespace
}  // namespace vsr::detail
