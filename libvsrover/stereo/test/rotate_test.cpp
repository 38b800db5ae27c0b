// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/rotate.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover_test/data.h"
#include "vsrover_test/warp.h"

namespace vsr {
namespace {

TEST(Rotate, PointRotationMatchesTestWarpConvention) {
  test::Motion m;
  m.rollDeg = 3.0;
  m.cx = 319.5;
  m.cy = 239.5;
  for (const Point2d p : {Point2d{10.0, 20.0}, Point2d{600.0, 400.0}, Point2d{319.5, 0.0}}) {
    const cv::Point2d q = test::apply(m, cv::Point2d(p.x, p.y));
    const Point2d r = rotatePoint(p, 3.0, imageCentre(Size{640, 480}));
    EXPECT_NEAR(r.x, q.x, 1e-9);
    EXPECT_NEAR(r.y, q.y, 1e-9);
  }
}

TEST(Rotate, ImageRotationAgreesWithOpenCvWarpOnRealTexture) {
  const cv::Mat gravel = test::loadGrayMat(test::dataFile("gravel.png"));
  const GrayImage src = test::toGrayImage(gravel);
  GrayImage rotated;
  rotateImage(view(src), 2.0, rotated);
  test::Motion m;
  m.rollDeg = 2.0;
  m.cx = (src.width() - 1) / 2.0;
  m.cy = (src.height() - 1) / 2.0;
  const cv::Mat ref = test::warp(gravel, m);  // bicubic: compare away from the border
  double sum = 0.0;
  int n = 0;
  for (int y = 40; y < src.height() - 40; ++y) {
    for (int x = 40; x < src.width() - 40; ++x) {
      sum += std::abs(static_cast<double>(rotated(x, y)) - ref.at<std::uint8_t>(y, x));
      ++n;
    }
  }
  EXPECT_LT(sum / n, 4.0);  // bilinear vs bicubic on a rough texture: a few grey levels
  // The identity is exact.
  GrayImage same;
  rotateImage(view(src), 0.0, same);
  EXPECT_EQ(
      std::memcmp(same.data(), src.data(), static_cast<std::size_t>(src.width() * src.height())),
      0);
}

TEST(Rotate, RejectsNonFiniteAngle) {
  const GrayImage img(8, 8, 100);
  GrayImage out;
  EXPECT_THROW(rotateImage(view(img), std::nan(""), out), InvalidArgument);
}

}  // namespace
}  // namespace vsr
