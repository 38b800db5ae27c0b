// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/signal/dog.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/random_image.h"

namespace vsr {
namespace {

using test::randomImage;

// Reference DoG straight from the documented definition, border replicated.
std::int64_t naiveBox(const GrayImage& img, int x, int y, int n) {
  std::int64_t s = 0;
  for (int j = y - n / 2; j < y - n / 2 + n; ++j) {
    for (int i = x - n / 2; i < x - n / 2 + n; ++i) {
      s += img(std::clamp(i, 0, img.width() - 1), std::clamp(j, 0, img.height() - 1));
    }
  }
  return s;
}

std::int64_t naiveDog(const GrayImage& img, int x, int y, const DogOptions& o) {
  return naiveBox(img, x, y, o.inner) * o.outer * o.outer -
         naiveBox(img, x, y, o.outer) * o.inner * o.inner;
}

class DogWindows : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(DogWindows, MatchesDefinitionEverywhereIncludingBorders) {
  const DogOptions o{GetParam().first, GetParam().second};
  const GrayImage img = randomImage(37, 29, 5);
  Image<std::int32_t> dog;
  computeDog(view(img), o, dog);
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      ASSERT_EQ(dog(x, y), naiveDog(img, x, y, o)) << "at " << x << "," << y;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, DogWindows,
                         ::testing::Values(std::pair{10, 14}, std::pair{3, 5}, std::pair{4, 9},
                                           std::pair{1, 2}, std::pair{16, 21}));

TEST(Dog, LargestWindowsDoNotOverflow) {
  GrayImage white(60, 60, 255);
  for (int y = 0; y < 60; y += 2) {
    for (int x = 0; x < 30; ++x) white(x, y) = 0;
  }
  const DogOptions o{DogOptions::kMaxWindow - 1, DogOptions::kMaxWindow};
  Image<std::int32_t> dog;
  computeDog(view(white), o, dog);
  for (int y = 0; y < 60; y += 9) {
    for (int x = 0; x < 60; x += 9) ASSERT_EQ(dog(x, y), naiveDog(white, x, y, o));
  }
}

TEST(Dog, FlatAndLinearRampGiveZero) {
  GrayImage ramp(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) ramp(x, y) = static_cast<std::uint8_t>(2 * x + y);
  }
  Image<std::int32_t> dog;
  computeDog(view(ramp), DogOptions{}, dog);
  // Away from the border, both window means equal the ramp at the common centre.
  for (int y = 8; y < 56; ++y) {
    for (int x = 8; x < 56; ++x) ASSERT_EQ(dog(x, y), 0) << x << "," << y;
  }
}

TEST(Dog, InvalidWindowsAreNamed) {
  try {
    DogOptions{14, 10}.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("outer window 10"), std::string::npos) << e.what();
  }
  EXPECT_THROW((DogOptions{0, 4}.validate()), InvalidArgument);
  EXPECT_THROW((DogOptions{10, 46}.validate()), InvalidArgument);
  EXPECT_NO_THROW((DogOptions{10, 14}.validate()));
}

}  // namespace
}  // namespace vsr
