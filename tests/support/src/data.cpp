// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover_test/data.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "vsrover/core/error.h"

namespace vsr::test {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> searchFolders() {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("VSR_DEBIAN_DATA_DIR"); env != nullptr && *env != '\0') {
    roots.emplace_back(env);
  }
  roots.emplace_back(VSR_DEFAULT_DEBIAN_DATA_DIR);
  roots.emplace_back("/");  // installed packages
  std::vector<fs::path> folders;
  for (const auto& root : roots) {
    folders.push_back(root / "usr/lib/python3/dist-packages/skimage/data");
    folders.push_back(root / "usr/share/doc/opencv-doc/examples/data");
  }
  if (const char* env = std::getenv("VSR_VISP_IMAGES_DIR"); env != nullptr && *env != '\0') {
    folders.emplace_back(env);
  }
  folders.emplace_back(VSR_DEFAULT_VISP_IMAGES_DIR);
  return folders;
}

}  // namespace

fs::path dataFile(std::string_view name) {
  std::string tried;
  for (const auto& folder : searchFolders()) {
    const fs::path candidate = folder / fs::path(name);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate;
    tried += "\n  " + folder.string();
  }
  throw IoError("test data file '" + std::string(name) +
                "' not found; run scripts/setup.sh to fetch the data packages. Searched:" + tried);
}

cv::Mat loadGrayMat(const fs::path& path) {
  cv::Mat m = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw IoError("cannot read image '" + path.string() + "'");
  return m;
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
  return cv::Mat(image.height(), image.width(), CV_8UC1,
                 const_cast<std::uint8_t*>(image.data()));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

}  // namespace vsr::test
