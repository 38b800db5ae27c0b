// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/correlator.h"

#include <gtest/gtest.h>

#include "random_signs.h"

#include "vsrover/core/error.h"

namespace vsr {
namespace {

TEST(Correlator, FindsTheTemplateWhereItWasCutWithPerfectScore) {
  const SignImage img = testing::randomSigns(Size{128, 120}, 21);
  const SignTemplate t = SignTemplate::cut(img, 70, 33);
  Correlator c;
  const Match m = c.search(t, img);
  EXPECT_EQ(m.best.x, 70);
  EXPECT_EQ(m.best.y, 33);
  EXPECT_EQ(m.best.score, 1024);
  EXPECT_EQ(m.maxScore, 1024);
  EXPECT_DOUBLE_EQ(m.normalizedScore(), 1.0);
  EXPECT_EQ(m.searched, (Rect{16, 16, 97, 89}));  // 8,633 positions, as the paper's case
  ASSERT_TRUE(m.second.has_value());
  // Random bits: the best unrelated position agrees on about half of the bits.
  EXPECT_GT(m.second->score, 512);
  EXPECT_LT(m.second->score, 640);
  EXPECT_GT(std::max(std::abs(m.second->x - 70), std::abs(m.second->y - 33)), m.exclusionRadius);
  EXPECT_EQ(m.exclusionRadius, 8);
  EXPECT_NEAR(m.ratio(), m.second->score / 1024.0, 1e-12);
  EXPECT_EQ(m.margin(), 1024 - m.second->score);
  // Surface is kept and agrees with the match.
  EXPECT_EQ(c.surface().at(70, 33), 1024);
  EXPECT_EQ(c.surface().anchors, m.searched);
}

TEST(Correlator, WindowIsClippedAndReported) {
  const SignImage img = testing::randomSigns(Size{128, 120}, 22);
  const SignTemplate t = SignTemplate::cut(img, 20, 100);
  Correlator c;
  SearchOptions o;
  o.window = Rect{0, 90, 40, 40};  // crosses the left and bottom limits
  const Match m = c.search(t, img, o);
  EXPECT_EQ(m.searched, (Rect{16, 90, 24, 15}));
  EXPECT_EQ(m.best.x, 20);
  EXPECT_EQ(m.best.y, 100);
  o.window = Rect{200, 200, 10, 10};
  try {
    (void)c.search(t, img, o);
    FAIL() << "window off the image accepted";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("200,200,10x10"), std::string::npos) << e.what();
  }
}

TEST(Correlator, SecondPeakFindsARepeatedPattern) {
  SignImage img = testing::randomSigns(Size{128, 120}, 23);
  const SignTemplate t = SignTemplate::cut(img, 30, 30);
  // Paste a copy with 40 bits flipped at anchor (90, 80).
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x)
      img.setSign(90 - 16 + x, 80 - 16 + y, t.sign(x, y) != (y * 32 + x < 40));
  }
  Correlator c;
  const Match m = c.search(t, img);
  EXPECT_EQ(m.best.score, 1024);
  ASSERT_TRUE(m.second.has_value());
  EXPECT_EQ(m.second->x, 90);
  EXPECT_EQ(m.second->y, 80);
  EXPECT_EQ(m.second->score, 1024 - 40);
  EXPECT_EQ(m.margin(), 40);
}

TEST(Correlator, SubpixelStaysOnIntegerPeakForSymmetricSurface) {
  const SignImage img = testing::randomSigns(Size{128, 120}, 24);
  const SignTemplate t = SignTemplate::cut(img, 64, 60);
  Correlator c;
  for (SubpixelMethod method :
       {SubpixelMethod::kNone, SubpixelMethod::kParabola, SubpixelMethod::kEquiangular}) {
    SearchOptions o;
    o.subpixel = method;
    const Match m = c.search(t, img, o);
    EXPECT_NEAR(m.position.x, 64.0, 0.5) << subpixelMethodName(method);
    EXPECT_NEAR(m.position.y, 60.0, 0.5);
    EXPECT_EQ(m.refinedX, method != SubpixelMethod::kNone);
  }
}

TEST(Correlator, RefusesMismatchedProvenanceAndOversizeTemplate) {
  const SignImage img = testing::randomSigns(Size{128, 120}, 25);
  const SignTemplate t = SignTemplate::cut(img, 64, 60);
  SignImage other(Size{128, 120}, false, SignImageInfo{Size{128, 120}, DogOptions{8, 12}, 1.0});
  Correlator c;
  try {
    (void)c.search(t, other);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("10/14"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("8/12"), std::string::npos) << e.what();
  }
  const SignImage small = testing::randomSigns(Size{20, 20}, 26);
  try {
    (void)c.search(t, small);
    FAIL();
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("32x32"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("20x20"), std::string::npos) << e.what();
  }
  SearchOptions o;
  o.exclusionRadius = -1;
  EXPECT_THROW((void)c.search(t, img, o), InvalidArgument);
}

TEST(Correlator, EveryKernelGivesTheSameMatch) {
  const SignImage img = testing::randomSigns(Size{160, 100}, 27);
  const SignTemplate t = SignTemplate::cut(testing::randomSigns(Size{160, 100}, 28), 50, 50);
  const Match ref = Correlator(Kernel::kScalar).search(t, img);
  for (Kernel k : availableKernels()) {
    const Match m = Correlator(k).search(t, img);
    EXPECT_EQ(m.best.x, ref.best.x) << kernelName(k);
    EXPECT_EQ(m.best.y, ref.best.y);
    EXPECT_EQ(m.best.score, ref.best.score);
    EXPECT_EQ(m.position, ref.position);
  }
}

}  // namespace
}  // namespace vsr
