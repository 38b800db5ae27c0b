// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_test/warp.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vsr::test {
namespace {

cv::Matx23d geometric(const Motion& m) {
  const double a = m.rollDeg * std::numbers::pi / 180.0;
  const double c = m.scale * std::cos(a);
  const double s = m.scale * std::sin(a);
  // p' = R*S*(p - centre) + centre + shift; screen y points down, so "counter-clockwise on
  // screen" is a negative angle in the usual (x right, y down) matrix.
  return cv::Matx23d(c, s, m.cx - c * m.cx - s * m.cy + m.dx,  //
                     -s, c, m.cy + s * m.cx - c * m.cy + m.dy);
}

}  // namespace

cv::Point2d apply(const Motion& m, cv::Point2d p) {
  const cv::Matx23d a = geometric(m);
  return {a(0, 0) * p.x + a(0, 1) * p.y + a(0, 2), a(1, 0) * p.x + a(1, 1) * p.y + a(1, 2)};
}

cv::Mat warp(const cv::Mat& src, const Motion& m) {
  cv::Mat moved;
  cv::warpAffine(src, moved, cv::Mat(geometric(m)), src.size(), cv::INTER_CUBIC,
                 cv::BORDER_REFLECT101);
  cv::Mat f;
  moved.convertTo(f, CV_32F, m.gain, m.offset);
  if (m.noiseSigma > 0.0) {
    cv::Mat noise(f.size(), CV_32F);
    cv::RNG rng(m.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, m.noiseSigma);
    f += noise;
  }
  cv::Mat out;
  f.convertTo(out, CV_8U);  // saturating
  if (m.jpegQuality > 0) {
    std::vector<std::uint8_t> buf;
    cv::imencode(".jpg", out, buf, {cv::IMWRITE_JPEG_QUALITY, m.jpegQuality});
    out = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
  }
  return out;
}

}  // namespace vsr::test
