// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/correlate/sign_template.h"

#include <gtest/gtest.h>

#include "random_signs.h"

#include "vsrover/core/error.h"
#include "vsrover/correlate/texture.h"

namespace vsr {
namespace {

TEST(SignTemplate, CutCopiesBitsAroundTheAnchor) {
  const SignImage img = testing::randomSigns(Size{200, 90}, 31, true);
  for (Size size : {Size{32, 32}, Size{16, 16}, Size{64, 64}, Size{33, 7}, Size{100, 20}}) {
    const SignTemplate t = SignTemplate::cut(img, 120, 45, size);
    EXPECT_EQ(t.maxScore(), size.width * size.height);
    EXPECT_EQ(t.sourceAnchorX(), 120);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        ASSERT_EQ(t.sign(x, y), img.sign(120 - size.width / 2 + x, 45 - size.height / 2 + y));
        ASSERT_EQ(t.weak(x, y), img.weak(120 - size.width / 2 + x, 45 - size.height / 2 + y));
      }
      // Bits past the width are zero in every chunk.
      const int tail = size.width % 64;
      if (tail != 0) {
        EXPECT_EQ(t.row(y)[t.chunksPerRow() - 1] >> tail, 0U);
      }
    }
  }
}

TEST(SignTemplate, RefusesBorderCrossingAndOversizeWithSizesInMessage) {
  const SignImage img = testing::randomSigns(Size{128, 120}, 32);
  try {
    (void)SignTemplate::cut(img, 10, 60);
    FAIL() << "template crossing the left border accepted";
  } catch (const SizeError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("32x32"), std::string::npos) << msg;
    EXPECT_NE(msg.find("128x120"), std::string::npos) << msg;
    EXPECT_NE(msg.find("columns -6..25"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW((void)SignTemplate::cut(img, 16, 16));           // touches the corner
  EXPECT_THROW((void)SignTemplate::cut(img, 113, 60), SizeError);  // one past the right edge
  EXPECT_NO_THROW((void)SignTemplate::cut(img, 112, 60));          // touches the right edge
  const SignImage small = testing::randomSigns(Size{24, 24}, 33);
  try {
    (void)SignTemplate::cut(small, 12, 12);
    FAIL();
  } catch (const SizeError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than the 24x24"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)SignTemplate::cut(img, 64, 60, Size{2, 32}), SizeError);
}

TEST(Texture, RandomPatchIsTexturedUniformIsNot) {
  const SignImage img = testing::randomSigns(Size{64, 64}, 34, true);
  const TextureReport r = SignTemplate::cut(img, 32, 32).texture();
  ASSERT_TRUE(r.strongFraction.has_value());
  EXPECT_NEAR(*r.strongFraction, 0.75, 0.05);  // weak = coin && coin
  EXPECT_NEAR(r.signBalance, 1.0, 0.1);
  EXPECT_TRUE(assessTexture(r).textured);

  SignImage blank(Size{64, 64}, true, SignImageInfo{Size{64, 64}, DogOptions{}, 1.0});
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) blank.setWeak(x, y, true);
  }
  const TextureVerdict v = assessTexture(SignTemplate::cut(blank, 32, 32).texture());
  EXPECT_FALSE(v.textured);
  EXPECT_NE(v.reason.find("too little texture"), std::string::npos) << v.reason;

  SignImage blob(Size{64, 64}, false, SignImageInfo{Size{64, 64}, DogOptions{}, 1.0});
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) blob.setSign(x, y, true);
  }
  const TextureVerdict b = assessTexture(SignTemplate::cut(blob, 32, 32).texture());
  EXPECT_FALSE(b.textured);
  EXPECT_NE(b.reason.find("one sign"), std::string::npos) << b.reason;
  EXPECT_THROW(assessTexture(r, TextureOptions{1.5, 0.3}), InvalidArgument);
}

}  // namespace
}  // namespace vsr
