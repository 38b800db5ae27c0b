// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/range_correlator.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/stereo/roll.h"
#include "vsrover_test/data.h"
#include "vsrover_test/warp.h"

namespace vsr {
namespace {

// A 640x480 real texture (gravel magnified a little).
cv::Mat leftImage(const char* name = "gravel.png") {
  const cv::Mat src = test::loadGrayMat(test::dataFile(name));
  cv::Mat out;
  cv::resize(src, out, cv::Size(640, 480), 0, 0, cv::INTER_CUBIC);
  return out;
}

// The right view of a fronto-parallel scene at disparity d (x_right = x_left - d), with noise.
cv::Mat rightImage(const cv::Mat& left, double d, double rollDeg = 0.0, std::uint64_t seed = 1) {
  test::Motion m;
  m.dx = -d;
  m.rollDeg = rollDeg;
  m.cx = (left.cols - 1) / 2.0;
  m.cy = (left.rows - 1) / 2.0;
  m.noiseSigma = 1.5;
  m.seed = seed;
  return test::warp(left, m);
}

RangeCorrelatorOptions fullRes() {
  RangeCorrelatorOptions o;
  o.frontEnd.subsample = std::nullopt;
  return o;
}

TEST(RangeCorrelator, MeasuresSubpixelDisparityInFullResolutionPixels) {
  const cv::Mat left = leftImage();
  for (const bool full : {false, true}) {
    RangeCorrelator rc(full ? fullRes() : RangeCorrelatorOptions{});
    double worst = 0.0;
    for (const double d : {12.3, 40.0, 87.6, 150.25}) {
      const cv::Mat right = rightImage(left, d, 0.0, static_cast<std::uint64_t>(d * 10));
      const GrayImage l = test::toGrayImage(left);
      const GrayImage r = test::toGrayImage(right);
      const DisparityMeasurement m = rc.measure(view(l), view(r), Point2d{400.0, 240.0});
      ASSERT_TRUE(m.valid) << disparityStatusName(m.status) << ": " << m.reason;
      worst = std::max(worst, std::abs(m.disparity - d));
      EXPECT_NEAR(m.verticalOffset, 0.0, full ? 0.3 : 1.0);
      EXPECT_GT(m.score, 0.7);
    }
    // Full resolution is sub-pixel; at 128x120 (5 px per working pixel) a fifth of a working px.
    EXPECT_LT(worst, full ? 0.25 : 1.0) << (full ? "full resolution" : "128x120");
  }
}

TEST(RangeCorrelator, ToleratesAFewRowsOfVerticalMisalignment) {
  const cv::Mat left = leftImage("gravel.png");
  test::Motion m;
  m.dx = -30.0;
  m.dy = 3.0;
  m.noiseSigma = 1.0;
  const GrayImage l = test::toGrayImage(left);
  const GrayImage r = test::toGrayImage(test::warp(left, m));
  RangeCorrelator rc(fullRes());
  const DisparityMeasurement ok = rc.measure(view(l), view(r), Point2d{300.0, 200.0});
  ASSERT_TRUE(ok.valid) << ok.reason;
  EXPECT_NEAR(ok.disparity, 30.0, 0.3);
  EXPECT_NEAR(ok.verticalOffset, 3.0, 0.3);
  RangeCorrelatorOptions narrow = fullRes();
  narrow.verticalTolerance = 0.0;
  RangeCorrelator rc0(narrow);
  const DisparityMeasurement off = rc0.measure(view(l), view(r), Point2d{300.0, 200.0});
  EXPECT_LT(off.score, ok.score);
}

TEST(RangeCorrelator, InvalidPointsGiveStatusesNotExceptions) {
  const cv::Mat left = leftImage();
  const GrayImage l = test::toGrayImage(left);
  const GrayImage r = test::toGrayImage(rightImage(left, 50.0));
  RangeCorrelator rc;
  rc.setImages(view(l), view(r));
  EXPECT_EQ(rc.measure(Point2d{5.0, 5.0}).status, DisparityStatus::kOutsideImage);
  EXPECT_EQ(rc.measure(Point2d{-100.0, 240.0}).status, DisparityStatus::kOutsideImage);
  EXPECT_EQ(rc.measure(Point2d{NAN, 240.0}).status, DisparityStatus::kOutsideImage);
  // The band runs off the right image: template at x = 90 with disparities up to 256.
  const DisparityMeasurement edge = rc.measure(Point2d{90.0, 240.0});
  EXPECT_FALSE(edge.valid);

  RangeCorrelatorOptions o;
  o.maxDisparity = 30.0;  // true disparity 50 lies beyond
  RangeCorrelator limited(o);
  const DisparityMeasurement lim = limited.measure(view(l), view(r), Point2d{400.0, 240.0});
  EXPECT_FALSE(lim.valid);
  EXPECT_TRUE(lim.status == DisparityStatus::kAtSearchLimit ||
              lim.status == DisparityStatus::kLowScore)
      << disparityStatusName(lim.status);

  const GrayImage flat(640, 480, 128);
  const DisparityMeasurement blank = rc.measure(view(flat), view(flat), Point2d{320.0, 240.0});
  EXPECT_EQ(blank.status, DisparityStatus::kLowTexture) << blank.reason;

  const GrayImage small(320, 240, 0);
  EXPECT_THROW(rc.setImages(view(l), view(small)), SizeError);
}

TEST(RangeCorrelator, OptionsValidateNamingTheField) {
  RangeCorrelatorOptions o;
  o.maxDisparity = -20.0;
  try {
    o.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("maxDisparity"), std::string::npos);
  }
  o = {};
  o.minScore = 0.2;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = {};
  o.templateSize = Size{2, 32};
  EXPECT_THROW(RangeCorrelator{o}, InvalidArgument);
}

TEST(RangeCorrelator, RollCorrectionRestoresTheScore) {
  const cv::Mat left = leftImage("gravel.png");
  const GrayImage l = test::toGrayImage(left);
  const GrayImage r = test::toGrayImage(rightImage(left, 1.0, 2.0));
  RangeCorrelatorOptions o = fullRes();
  o.templateSize = Size{96, 96};
  RangeCorrelator plain(o);
  const DisparityMeasurement m0 = plain.measure(view(l), view(r), Point2d{480.0, 300.0});
  o.rollDeg = 2.0;
  RangeCorrelator corrected(o);
  const DisparityMeasurement m1 = corrected.measure(view(l), view(r), Point2d{480.0, 300.0});
  ASSERT_TRUE(m1.valid) << m1.reason;
  EXPECT_GT(m1.score, m0.score + 0.03);
  EXPECT_NEAR(m1.disparity, 1.0, 0.3);
}

TEST(RangeCorrelator, EstimateRollRecoversAKnownRoll) {
  const cv::Mat left = leftImage("gravel.png");
  const GrayImage l = test::toGrayImage(left);
  for (const double roll : {-1.2, 0.7}) {
    const GrayImage r = test::toGrayImage(rightImage(left, 0.5, roll, 9));
    RollOptions ro;
    const RollEstimate e =
        estimateRoll({DistantView{"far", view(l), view(r), Point2d{320.0, 240.0}}},
                     RangeCorrelatorOptions{}, ro);
    EXPECT_TRUE(e.estimated);
    EXPECT_NEAR(e.deg, roll, 0.15) << e.briefReport();
    EXPECT_GE(e.bestScore, e.zeroScore);
    EXPECT_GT(e.curve.size(), 50U);
  }
}

TEST(RangeCorrelator, RangesWithTheTrackersOwnTemplate) {
  const cv::Mat left = leftImage();
  const GrayImage l = test::toGrayImage(left);
  const GrayImage r = test::toGrayImage(rightImage(left, 63.7));
  RangeCorrelator rc;
  rc.setImages(view(l), view(r));
  // A template cut by someone else (as the tracker does) from the same front end's left image.
  const SignTemplate t = SignTemplate::cut(rc.leftSigns(), 80, 60, Size{32, 32});
  const DisparityMeasurement m = rc.measure(t, Point2d{80.0, 60.0});
  ASSERT_TRUE(m.valid) << m.reason;
  EXPECT_NEAR(m.disparity, 63.7, 1.0);
  // The same as measuring at the template's camera-image position.
  const DisparityMeasurement p = rc.measure(rc.leftSigns().toSource(Point2d{80.0, 60.0}));
  EXPECT_DOUBLE_EQ(p.disparity, m.disparity);
  EXPECT_GT(rc.surface().anchors.width, 40);  // the band: 256 px / 5 px per working pixel
}

TEST(RangeCorrelator, MostTexturedPointAvoidsBlankParts) {
  cv::Mat left = leftImage("gravel.png");
  left(cv::Rect(0, 0, 320, 480)).setTo(100);  // left half blank
  const GrayImage l = test::toGrayImage(left);
  RangeCorrelator rc(fullRes());
  rc.setImages(view(l), view(l));
  const std::optional<Point2d> p = rc.mostTexturedPoint(Rect{200, 150, 240, 150});
  ASSERT_TRUE(p.has_value());
  EXPECT_GE(p->x, 320.0 + 16.0 - 1.0);
  EXPECT_FALSE(rc.mostTexturedPoint(Rect{0, 0, 10, 10}).has_value());
}

}  // namespace
}  // namespace vsr
