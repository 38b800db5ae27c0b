// SPDX-License-Identifier: GPL-2.0-or-later
#include "jpeg.h"

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"

namespace vsr::console::detail {

std::string encodeJpeg(const GrayImage& image, int quality) {
  if (image.empty()) return {};
  const cv::Mat m(image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data()));
  std::vector<std::uint8_t> buf;
  cv::imencode(".jpg", m, buf, {cv::IMWRITE_JPEG_QUALITY, quality});
  return std::string(buf.begin(), buf.end());
}

std::string cropJpeg(const std::string& jpeg, double u, double v, int width, int height) {
  GrayImage decoded;
  try {
    decoded = imageio::decodeGrayImage(
        std::span(reinterpret_cast<const std::uint8_t*>(jpeg.data()),  // NOLINT
                  jpeg.size()),
        "the template window's JPEG");
  } catch (const Exception&) {
    return {};  // a truncated or corrupt image shows no window (as documented in jpeg.h)
  }
  const cv::Mat img(decoded.height(), decoded.width(), CV_8UC1, decoded.data());
  const cv::Rect r(static_cast<int>(std::lround(u)) - width / 2,
                   static_cast<int>(std::lround(v)) - height / 2, width, height);
  const cv::Rect clipped = r & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.area() <= 0) return {};
  std::vector<std::uint8_t> out;
  cv::imencode(".jpg", img(clipped), out, {cv::IMWRITE_JPEG_QUALITY, 90});
  return std::string(out.begin(), out.end());
}

}  // namespace vsr::console::detail
