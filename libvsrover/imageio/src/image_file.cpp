// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/imageio/image_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "image_header.h"

#include "vsrover/core/error.h"

namespace vsr::imageio {
namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kMaxPixelsLimit = std::int64_t{1} << 30;  // CV_IO_MAX_IMAGE_PIXELS
constexpr std::uintmax_t kMaxFileBytesLimit =
    std::uintmax_t{std::numeric_limits<int>::max()};  // cv::Mat columns

std::string quoted(const fs::path& path) {
  return "image '" + path.string() + "'";
}

void checkPixels(std::int64_t width, std::int64_t height, const std::string& what,
                 const ImageReadOptions& options, const char* when) {
  if (width * height > options.maxPixels) {
    throw SizeError(what + " is " + std::to_string(width) + "x" + std::to_string(height) + " (" +
                    std::to_string(width * height) + " pixels), over the budget of " +
                    std::to_string(options.maxPixels) + " pixels (ImageReadOptions::maxPixels; " +
                    when + ")");
  }
}

void checkBytes(std::uintmax_t bytes, const std::string& what, const ImageReadOptions& options) {
  if (bytes > options.maxFileBytes) {
    throw SizeError(what + " is " + std::to_string(bytes) + " bytes, over the limit of " +
                    std::to_string(options.maxFileBytes) +
                    " bytes (ImageReadOptions::maxFileBytes)");
  }
}

// The checked decode behind every reader: the structure and the header's size first, then
// OpenCV, then the size of what OpenCV made of a format whose header is not read here.
cv::Mat decode(std::span<const std::uint8_t> bytes, const std::string& what,
               const ImageReadOptions& options) {
  checkBytes(bytes.size(), what, options);
  if (bytes.empty()) throw IoError(what + " is empty (0 bytes)");
  const detail::Inspection look = detail::inspect(bytes);
  if (!look.problem.empty()) throw IoError(what + " is " + look.problem);
  if (look.dimensions) {
    checkPixels(look.dimensions->width, look.dimensions->height, what, options,
                "refused before decoding");
  }
  // cv::imdecode reads the buffer and never writes it; the header only wraps it.
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                       const_cast<std::uint8_t*>(bytes.data()));  // NOLINT
  cv::Mat m;
  try {
    m = cv::imdecode(buffer, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    throw IoError(what + " is corrupt: OpenCV's decoder failed (" + e.what() + ")");
  }
  if (m.empty()) {
    if (look.format == detail::Format::other)
      throw IoError(what + " could not be decoded (not an image format OpenCV reads)");
    throw IoError(what + " is corrupt: OpenCV's " +
                  (look.format == detail::Format::png ? "PNG" : "JPEG") +
                  " decoder refused its data");
  }
  if (m.type() != CV_8UC1) throw IoError(what + " did not decode to 8-bit grey");
  if (!look.dimensions) checkPixels(m.cols, m.rows, what, options, "checked after decoding");
  return m;
}

std::vector<std::uint8_t> readFile(const fs::path& path, const ImageReadOptions& options) {
  const std::string what = quoted(path);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) throw IoError(what + " does not exist");
  if (ec) throw IoError("cannot read " + what + ": " + ec.message());
  if (!fs::is_regular_file(st)) throw IoError(what + " is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw IoError("cannot read " + what + ": " + ec.message());
  checkBytes(size, what, options);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + what + ": " + std::strerror(errno));
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(
      reinterpret_cast<char*>(bytes.data()),  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
      static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    throw IoError("cannot read " + what + ": got " + std::to_string(in.gcount()) + " of its " +
                  std::to_string(size) + " bytes (did it change while being read?)");
  }
  return bytes;
}

GrayImage toGrayImage(const cv::Mat& m) {
  GrayImage out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const auto* src = m.ptr<std::uint8_t>(y);
    std::copy(src, src + m.cols, out.row(y));
  }
  return out;
}

}  // namespace

void ImageReadOptions::validate() const {
  if (maxPixels < 1 || maxPixels > kMaxPixelsLimit) {
    throw InvalidArgument("ImageReadOptions: maxPixels " + std::to_string(maxPixels) +
                          " must be in [1, " + std::to_string(kMaxPixelsLimit) + "]");
  }
  if (maxFileBytes < 1 || maxFileBytes > kMaxFileBytesLimit) {
    throw InvalidArgument("ImageReadOptions: maxFileBytes " + std::to_string(maxFileBytes) +
                          " must be in [1, " + std::to_string(kMaxFileBytesLimit) + "]");
  }
}

cv::Mat readGrayMat(const fs::path& path, const ImageReadOptions& options) {
  options.validate();
  const std::vector<std::uint8_t> bytes = readFile(path, options);
  return decode(bytes, quoted(path), options);
}

GrayImage readGrayImage(const fs::path& path, const ImageReadOptions& options) {
  return toGrayImage(readGrayMat(path, options));
}

GrayImage decodeGrayImage(std::span<const std::uint8_t> bytes, std::string_view what,
                          const ImageReadOptions& options) {
  options.validate();
  return toGrayImage(decode(bytes, std::string(what), options));
}

void writeGrayImage(const fs::path& path, const GrayView& image) {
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

}  // namespace vsr::imageio
