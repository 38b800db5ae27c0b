// SPDX-License-Identifier: GPL-2.0-or-later
// Test helpers for report/: fresh temporary folders, reading PNGs back, pixel predicates.
#pragma once

#include <filesystem>
#include <string>

#include "vsrover/core/image.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report::testing {

/// A new, empty folder for one test (under gtest's temporary directory).
std::filesystem::path freshDir(const std::string& name);

/// Reads a PNG back with OpenCV (any depth/channels) and reports channels; throws on failure.
RgbImage readRgbPng(const std::filesystem::path& path);
GrayImage readGrayPng(const std::filesystem::path& path);
/// Channels of a PNG file as OpenCV reads it unchanged (1 grey, 3 colour).
int pngChannels(const std::filesystem::path& path);

/// Contents of a text file.
std::string readFile(const std::filesystem::path& path);

/// Mean of the three channels.
double luminance(Rgb c);
/// All channels below \p limit.
bool dark(Rgb c, int limit = 110);
/// All channels above \p limit.
bool light(Rgb c, int limit = 200);
/// Sum of absolute channel differences.
int distance(Rgb a, Rgb b);
/// Pixel at the rounded position (clamped to the image).
Rgb pixelAt(const RgbImage& image, Point2d p);
/// Whether a pixel within \p radius (Chebyshev) of \p p satisfies \p pred.
template <class Pred>
bool near(const RgbImage& image, Point2d p, int radius, Pred pred) {
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if (pred(pixelAt(image, Point2d{p.x + dx, p.y + dy}))) return true;
    }
  }
  return false;
}

}  // namespace vsr::report::testing
