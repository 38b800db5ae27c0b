// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/png.h"

#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "canvas.h"
#include "png_mat.h"

#include "vsrover/core/error.h"
#include "vsrover/report/files.h"

namespace vsr::report {
namespace detail {

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  cv::Mat encoded;  // a new matrix: converting into a header of `image` would alter the caller's
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, encoded, cv::COLOR_RGB2BGR);  // the PNG codec takes BGR
  } else {
    encoded = image;
  }
  std::vector<std::uint8_t> bytes;
  try {
    if (!cv::imencode(".png", encoded, bytes)) {
      throw IoError("cannot encode PNG for '" + path.string() + "'");
    }
  } catch (const cv::Exception& e) {
    throw IoError("cannot encode PNG for '" + path.string() + "': " + e.what());
  }
  writeBinaryFile(path,
                  std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace detail

void saveGray(const std::filesystem::path& path, GrayView image) {
  if (image.empty()) throw InvalidArgument("saveGray '" + path.string() + "': the image is empty");
  // const_cast: the header only reads (imencode takes a const matrix).
  const cv::Mat m(image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data()),
                  static_cast<std::size_t>(image.stride()));
  detail::writePng(path, m);
}

void saveGray(const std::filesystem::path& path, const GrayImage& image) {
  if (image.empty()) throw InvalidArgument("saveGray '" + path.string() + "': the image is empty");
  saveGray(path, view(image));
}

void saveRgb(const std::filesystem::path& path, const RgbImage& image) {
  if (image.empty()) throw InvalidArgument("saveRgb '" + path.string() + "': the image is empty");
  const cv::Mat m(image.height(), image.width(), CV_8UC3, const_cast<Rgb*>(image.data()));
  detail::writePng(path, m);
}

RgbImage toRgb(GrayView image) {
  RgbImage out(image.width(), image.height());
  for (int y = 0; y < image.height(); ++y) {
    const std::uint8_t* src = image.row(y);
    Rgb* dst = out.row(y);
    for (int x = 0; x < image.width(); ++x) dst[x] = Rgb{src[x], src[x], src[x]};
  }
  return out;
}

}  // namespace vsr::report
