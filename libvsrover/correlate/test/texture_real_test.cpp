// SPDX-License-Identifier: GPL-2.0-or-later
// Texture scores on real imagery: what a designation must refuse.
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/correlate/sign_template.h"
#include "vsrover/correlate/texture.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover_test/data.h"

namespace vsr {
namespace {

cv::Mat gravel640x480() {
  const cv::Mat g = test::loadGrayMat(test::dataFile("gravel.png"));
  cv::Mat big;
  cv::resize(g, big, cv::Size(640, 480), 0, 0, cv::INTER_CUBIC);
  return big;
}

// A blank patch (a flat sky or sand patch with sensor noise) is refused; real gravel is not.
TEST(FrontEndOnRealImages, BlankPatchWithSensorNoiseIsFlaggedUntextured) {
  cv::Mat img = gravel640x480();
  cv::Mat patch = img(cv::Rect(200, 160, 240, 160));
  patch.setTo(140);
  cv::Mat noise(patch.size(), CV_16S);
  cv::randn(noise, 0, 2.0);
  cv::Mat noisy;
  patch.convertTo(noisy, CV_16S);
  noisy += noise;
  noisy.convertTo(patch, CV_8U);
  SignFrontEnd fe;
  const SignImage s = fe.process(view(img));
  const TextureVerdict blank = assessTexture(SignTemplate::cut(s, 64, 60).texture());
  EXPECT_FALSE(blank.textured);
  EXPECT_NE(blank.reason.find("too little texture"), std::string::npos) << blank.reason;
  EXPECT_TRUE(assessTexture(SignTemplate::cut(s, 20, 20).texture()).textured);
}

}  // namespace
}  // namespace vsr
