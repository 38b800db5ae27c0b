// SPDX-License-Identifier: GPL-2.0-or-later
#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/adapt_visp.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr {
namespace {

TEST(Adapters, OpenCvRoiKeepsItsStride) {
  cv::Mat big(100, 200, CV_8UC1);
  cv::randu(big, 0, 255);
  const cv::Mat roi = big(cv::Rect(30, 20, 64, 50));
  const GrayView v = view(roi);
  EXPECT_EQ(v.width(), 64);
  EXPECT_EQ(v.height(), 50);
  EXPECT_EQ(v.stride(), 200);
  EXPECT_EQ(v.at(5, 7), roi.at<std::uint8_t>(7, 5));
  // Processing the ROI equals processing a compact copy.
  FrontEndOptions o;
  o.subsample = std::nullopt;
  SignFrontEnd fe(o);
  const SignImage a = fe.process(v);
  const cv::Mat copy = roi.clone();
  const SignImage b = fe.process(view(copy));
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 64; ++x) ASSERT_EQ(a.sign(x, y), b.sign(x, y));
  }
}

TEST(Adapters, OpenCvRefusesColourAndEmpty) {
  const cv::Mat colour(10, 10, CV_8UC3);
  try {
    (void)view(colour);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("3 channel"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)view(cv::Mat()), InvalidArgument);
}

TEST(Adapters, VispImage) {
  vpImage<unsigned char> I(48, 64, 0);
  I[10][20] = 200;
  const GrayView v = view(I);
  EXPECT_EQ(v.width(), 64);
  EXPECT_EQ(v.height(), 48);
  EXPECT_EQ(v.at(20, 10), 200);
}

}  // namespace
}  // namespace vsr
