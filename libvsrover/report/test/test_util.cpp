// SPDX-License-Identifier: GPL-2.0-or-later
#include "test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "vsrover/core/error.h"

namespace vsr::report::testing {

std::filesystem::path freshDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                              ("vsr_report_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

RgbImage readRgbPng(const std::filesystem::path& path) {
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw IoError("test: cannot read '" + path.string() + "'");
  RgbImage out(bgr.cols, bgr.rows);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b& v = bgr.at<cv::Vec3b>(y, x);
      out(x, y) = Rgb{v[2], v[1], v[0]};
    }
  }
  return out;
}

GrayImage readGrayPng(const std::filesystem::path& path) {
  const cv::Mat g = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (g.empty() || g.type() != CV_8UC1) {
    throw IoError("test: '" + path.string() + "' is not an 8-bit grey PNG");
  }
  GrayImage out(g.cols, g.rows);
  for (int y = 0; y < g.rows; ++y)
    std::copy(g.ptr<std::uint8_t>(y), g.ptr<std::uint8_t>(y) + g.cols, out.row(y));
  return out;
}

int pngChannels(const std::filesystem::path& path) {
  const cv::Mat m = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  return m.empty() ? 0 : m.channels();
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double luminance(Rgb c) {
  return (c.r + c.g + c.b) / 3.0;
}

bool dark(Rgb c, int limit) {
  return c.r < limit && c.g < limit && c.b < limit;
}

bool light(Rgb c, int limit) {
  return c.r > limit && c.g > limit && c.b > limit;
}

int distance(Rgb a, Rgb b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

Rgb pixelAt(const RgbImage& image, Point2d p) {
  const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, image.width() - 1);
  const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, image.height() - 1);
  return image(x, y);
}

}  // namespace vsr::report::testing
