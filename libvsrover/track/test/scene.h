// SPDX-License-Identifier: GPL-2.0-or-later
// Test scenes for the track/ unit tests: real textures (docs/references.md, section 4) made into
// 640x480 camera frames, moved by known motions with vsr::test::warp().
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vsrover_test/data.h"
#include "vsrover_test/warp.h"

namespace vsr::test {

// A 640x480 frame of the named texture (e.g. "gravel.png"), magnified 1.6x so that it fills the
// frame.
inline cv::Mat sceneFrame(const std::string& texture) {
  const cv::Mat tex = loadGrayMat(dataFile(texture));
  cv::Mat big;
  cv::resize(tex, big, cv::Size(), 1.6, 1.6, cv::INTER_CUBIC);
  const int x0 = (big.cols - 640) / 2;
  const int y0 = (big.rows - 480) / 2;
  return big(cv::Rect(x0, y0, 640, 480)).clone();
}

}  // namespace vsr::test
