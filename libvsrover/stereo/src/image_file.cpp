// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/image_file.h"

#include <algorithm>
#include <system_error>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vsrover/core/error.h"

namespace vsr {

GrayImage readGrayImage(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw IoError("image file '" + path.string() + "' does not exist or is not a file");
  }
  cv::Mat m;
  try {
    m = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    throw IoError("cannot read image '" + path.string() + "': " + e.what());
  }
  if (m.empty() || m.type() != CV_8UC1) {
    throw IoError("cannot read image '" + path.string() + "' (not an image format OpenCV reads)");
  }
  GrayImage out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const auto* src = m.ptr<std::uint8_t>(y);
    std::copy(src, src + m.cols, out.row(y));
  }
  return out;
}

void writeGrayImage(const std::filesystem::path& path, const GrayView& image) {
  if (image.empty()) throw InvalidArgument("writeGrayImage: the image is empty");
  cv::Mat m(image.height(), image.width(), CV_8UC1);
  for (int y = 0; y < image.height(); ++y) {
    std::copy(image.row(y), image.row(y) + image.width(), m.ptr<std::uint8_t>(y));
  }
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, 9};
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), m, params);
  } catch (const cv::Exception& e) {
    throw IoError("cannot write image '" + path.string() + "': " + e.what());
  }
  if (!ok) throw IoError("cannot write image '" + path.string() + "'");
}

}  // namespace vsr
