// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_test/data.h"

#include <string>

#include "vsrover/core/data_path.h"
#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"

namespace vsr::test {
namespace fs = std::filesystem;

fs::path dataFile(std::string_view name) {
  return DataPath::standard().find(std::string(name));
}

cv::Mat loadGrayMat(const fs::path& path) {
  return imageio::readGrayMat(path);
}

GrayImage toGrayImage(const cv::Mat& mat) {
  if (mat.type() != CV_8UC1) throw InvalidArgument("toGrayImage: matrix is not CV_8UC1");
  GrayImage out(mat.cols, mat.rows);
  for (int y = 0; y < mat.rows; ++y) {
    const auto* src = mat.ptr<std::uint8_t>(y);
    std::copy(src, src + mat.cols, out.row(y));
  }
  return out;
}

cv::Mat asMat(const GrayImage& image) {
  // OpenCV's header takes a non-const pointer; callers treat the result as read-only.
  return cv::Mat(
      image.height(), image.width(), CV_8UC1,
      const_cast<std::uint8_t*>(image.data()));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

}  // namespace vsr::test
