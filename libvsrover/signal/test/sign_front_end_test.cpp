// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/sign_front_end.h"

#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/signal/dog.h"
#include "vsrover/signal/subsample.h"
#include "vsrover_test/random_image.h"

namespace vsr {
namespace {

using test::randomImage;

TEST(SignFrontEnd, BitsFollowTheDogSignAndWeakThreshold) {
  const GrayImage img = randomImage(200, 90, 9);
  FrontEndOptions o;
  o.subsample = std::nullopt;
  o.dog = DogOptions{3, 5};
  o.weakThreshold = 4.0;
  SignFrontEnd fe(o);
  const SignImage s = fe.process(view(img));
  Image<std::int32_t> dog;
  computeDog(view(img), o.dog, dog);
  const double scale = static_cast<double>(o.dog.scale());
  int weakCount = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      ASSERT_EQ(s.sign(x, y), dog(x, y) > 0) << x << "," << y;
      const bool weak = std::abs(dog(x, y)) / scale <= o.weakThreshold;
      ASSERT_EQ(s.weak(x, y), weak) << x << "," << y;
      weakCount += weak ? 1 : 0;
    }
  }
  EXPECT_GT(weakCount, 0);
  EXPECT_LT(weakCount, img.width() * img.height());
}

TEST(SignFrontEnd, PaddingBitsAreZero) {
  const GrayImage img = randomImage(130, 40, 2);  // 130 = two words + 2 bits
  FrontEndOptions o;
  o.subsample = std::nullopt;
  SignFrontEnd fe(o);
  const SignImage s = fe.process(view(img));
  ASSERT_GE(s.wordsPerRow(), 130 / 64 + 2);
  for (int y = 0; y < s.height(); ++y) {
    EXPECT_EQ(s.signRow(y)[2] >> 2, 0U) << "row " << y;
    for (int k = 3; k < s.wordsPerRow(); ++k) EXPECT_EQ(s.signRow(y)[k], 0U);
  }
}

TEST(SignFrontEnd, ZeroDogRuleFlatImageIsAllZeroAndWeak) {
  const GrayImage flat(128, 120, 77);
  SignFrontEnd fe;
  const SignImage s = fe.process(view(flat));
  for (int y = 0; y < s.height(); ++y) {
    for (int x = 0; x < s.width(); ++x) {
      ASSERT_FALSE(s.sign(x, y));
      ASSERT_TRUE(s.weak(x, y));
    }
  }
}

TEST(SignFrontEnd, SubsamplesThenFiltersAndRecordsProvenance) {
  const GrayImage img = randomImage(640, 480, 4);
  SignFrontEnd fe;  // paper defaults
  const SignImage s = fe.process(view(img));
  EXPECT_EQ(s.size(), (Size{128, 120}));
  EXPECT_EQ(s.info().source, (Size{640, 480}));
  EXPECT_EQ(s.info().dog, (DogOptions{10, 14}));
  EXPECT_DOUBLE_EQ(s.scaleX(), 5.0);
  EXPECT_DOUBLE_EQ(s.scaleY(), 4.0);
  // The same as subsampling by hand, then a full-resolution front end.
  GrayImage small;
  subsampleArea(view(img), Size{128, 120}, small);
  FrontEndOptions full;
  full.subsample = std::nullopt;
  const SignImage t = SignFrontEnd(full).process(view(small));
  for (int y = 0; y < 120; ++y) {
    for (int x = 0; x < 128; ++x) ASSERT_EQ(s.sign(x, y), t.sign(x, y));
  }
  EXPECT_EQ(fe.subsampled().size(), (Size{128, 120}));
}

TEST(SignImage, SourceMappingRoundTripsPixelCentres) {
  const SignImage s(Size{128, 120}, false, SignImageInfo{Size{640, 480}, DogOptions{}, 1.0});
  // Sign pixel 0 covers camera columns 0..4, whose centre is 2.
  EXPECT_DOUBLE_EQ(s.toSource(Point2d{0, 0}).x, 2.0);
  EXPECT_DOUBLE_EQ(s.toSource(Point2d{0, 0}).y, 1.5);
  const Point2d p{321.25, 17.5};
  const Point2d q = s.toSource(s.fromSource(p));
  EXPECT_NEAR(q.x, p.x, 1e-12);
  EXPECT_NEAR(q.y, p.y, 1e-12);
}

TEST(SignFrontEnd, BadOptionsAndSizesAreRefusedWithNames) {
  FrontEndOptions bad;
  bad.weakThreshold = -1.0;
  EXPECT_THROW(SignFrontEnd{bad}, InvalidArgument);
  bad.weakThreshold = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SignFrontEnd{bad}, InvalidArgument);
  SignFrontEnd fe;
  const GrayImage tiny(100, 100, 0);
  try {
    (void)fe.process(view(tiny));
    FAIL() << "100x100 image subsampled to 128x120";
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("100x100"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("128x120"), std::string::npos) << e.what();
  }
  FrontEndOptions full;
  full.subsample = std::nullopt;
  const GrayImage small(12, 30, 0);
  EXPECT_THROW((void)SignFrontEnd(full).process(view(small)), SizeError);  // < outer window
}

}  // namespace
}  // namespace vsr
