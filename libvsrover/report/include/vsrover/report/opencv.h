// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Optional bridge between report images and OpenCV matrices. Header-only: including it needs
/// OpenCV's headers and opencv_core on the caller's side (vsrover::report does not export them).
#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "vsrover/core/error.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report {

/// A BGR (OpenCV order) CV_8UC3 copy of \p image, e.g. for cv::imshow or a video writer.
inline cv::Mat toBgrMat(const RgbImage& image) {
  cv::Mat m(image.height(), image.width(), CV_8UC3);
  for (int y = 0; y < image.height(); ++y) {
    const Rgb* src = image.row(y);
    auto* dst = m.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.width(); ++x) dst[x] = cv::Vec3b(src[x].b, src[x].g, src[x].r);
  }
  return m;
}

/// An RgbImage from a CV_8UC3 (BGR) or CV_8UC1 (grey) matrix, e.g. a camera frame to overlay.
/// \throws vsr::InvalidArgument for an empty matrix or another type.
inline RgbImage fromMat(const cv::Mat& m) {
  if (m.empty()) throw InvalidArgument("fromMat: the matrix is empty");
  if (m.type() != CV_8UC3 && m.type() != CV_8UC1) {
    throw InvalidArgument("fromMat: expected CV_8UC3 (BGR) or CV_8UC1, got type " +
                          std::to_string(m.type()));
  }
  RgbImage out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    Rgb* dst = out.row(y);
    if (m.type() == CV_8UC3) {
      const auto* src = m.ptr<cv::Vec3b>(y);
      for (int x = 0; x < m.cols; ++x) dst[x] = Rgb{src[x][2], src[x][1], src[x][0]};
    } else {
      const auto* src = m.ptr<std::uint8_t>(y);
      for (int x = 0; x < m.cols; ++x) dst[x] = Rgb{src[x], src[x], src[x]};
    }
  }
  return out;
}

}  // namespace vsr::report
