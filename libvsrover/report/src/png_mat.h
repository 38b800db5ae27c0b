// SPDX-License-Identifier: GPL-2.0-or-later
// Private: encoding OpenCV matrices as PNG files.
#pragma once

#include <filesystem>

#include <opencv2/core.hpp>

namespace vsr::report::detail {

/// Writes a CV_8UC1 or RGB-ordered CV_8UC3 matrix as PNG (creating parent folders).
/// \throws vsr::IoError naming the path.
void writePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace vsr::report::detail
