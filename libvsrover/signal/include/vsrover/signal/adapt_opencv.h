// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Views of OpenCV matrices as vsr::GrayView (no copy). Header-only: including it needs
/// OpenCV's headers on the include path (vsrover::vsrover provides them); signal/ does not.
#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "vsrover/core/error.h"
#include "vsrover/core/image.h"

namespace vsr {

/// A view of a CV_8UC1 matrix (any row step, e.g. a ROI of a larger matrix).
/// \throws vsr::InvalidArgument when \p m is not 8-bit single-channel or is empty.
inline GrayView view(const cv::Mat& m) {
  if (m.empty()) throw InvalidArgument("cv::Mat view: the matrix is empty");
  if (m.type() != CV_8UC1) {
    throw InvalidArgument("cv::Mat view: expected an 8-bit grey (CV_8UC1) matrix, got type " +
                          std::to_string(m.type()) + " with " + std::to_string(m.channels()) +
                          " channel(s)");
  }
  return GrayView(m.ptr<std::uint8_t>(0), m.cols, m.rows, static_cast<std::ptrdiff_t>(m.step[0]));
}

}  // namespace vsr
