// SPDX-License-Identifier: GPL-2.0-or-later
// The front end on real imagery from Debian packages (Debian packages: docs/references.md, section
// 4).
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover_test/data.h"
#include "vsrover_test/warp.h"

namespace vsr {
namespace {

double fractionOnes(const SignImage& s) {
  long ones = 0;
  for (int y = 0; y < s.height(); ++y) {
    for (int x = 0; x < s.width(); ++x) ones += s.sign(x, y) ? 1 : 0;
  }
  return static_cast<double>(ones) / static_cast<double>(s.size().area());
}

double agreement(const SignImage& a, const SignImage& b) {
  long same = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) same += a.sign(x, y) == b.sign(x, y) ? 1 : 0;
  }
  return static_cast<double>(same) / static_cast<double>(a.size().area());
}

cv::Mat gravel640x480() {
  const cv::Mat g = test::loadGrayMat(test::dataFile("gravel.png"));
  cv::Mat big;
  cv::resize(g, big, cv::Size(640, 480), 0, 0, cv::INTER_CUBIC);
  return big;
}

TEST(FrontEndOnRealImages, GravelSignsAreBalancedAndMostlyStrong) {
  const cv::Mat img = gravel640x480();
  SignFrontEnd fe;
  const SignImage s = fe.process(view(img));
  EXPECT_EQ(s.size(), (Size{128, 120}));
  EXPECT_NEAR(fractionOnes(s), 0.5, 0.08);
  long weak = 0;
  for (int y = 0; y < s.height(); ++y) {
    for (int x = 0; x < s.width(); ++x) weak += s.weak(x, y) ? 1 : 0;
  }
  EXPECT_LT(static_cast<double>(weak) / static_cast<double>(s.size().area()), 0.3);
}

// An offset that saturates nothing leaves the DoG, and so every sign, exactly unchanged: the
// area means shift by the same integer and the two window means cancel it.
TEST(FrontEndOnRealImages, OffsetWithoutSaturationChangesNoSign) {
  cv::Mat img;
  gravel640x480().convertTo(img, CV_8U, 200.0 / 255.0, 0.0);  // headroom for +40
  cv::Mat brighter = img + 40;
  SignFrontEnd fe;
  const SignImage a = fe.process(view(img));
  const SignImage b = fe.process(view(brighter));
  EXPECT_DOUBLE_EQ(agreement(a, b), 1.0);
}

TEST(FrontEndOnRealImages, GainAndNoiseFlipFewSigns) {
  const cv::Mat img = gravel640x480();
  SignFrontEnd fe;
  const SignImage ref = fe.process(view(img));
  for (double gain : {0.5, 1.5}) {
    test::Motion m;
    m.gain = gain;
    m.noiseSigma = 5.0;
    const SignImage s = fe.process(view(test::warp(img, m)));
    EXPECT_GT(agreement(ref, s), 0.9) << "gain " << gain;
  }
}

}  // namespace
}  // namespace vsr
