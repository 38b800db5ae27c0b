// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Locating the real test imagery shipped in Debian packages (docs/references.md, section 4).
#pragma once

#include <filesystem>
#include <string_view>

#include <opencv2/core.hpp>

#include "vsrover/core/image.h"

namespace vsr::test {

/// Full path of a data file by name, e.g. "gravel.png" (python3-skimage), "aloeL.jpg"
/// (opencv-doc) or "Klimt/Klimt.pgm" (visp-images-data), found on vsr::DataPath::standard().
/// Throws vsr::IoError naming the file and the folders searched: a missing data file fails the
/// test (it never skips it).
std::filesystem::path dataFile(std::string_view name);

/// Loads an image file as 8-bit grey through vsrover/imageio/image_file.h (vsr::IoError when it
/// cannot be read, is truncated or corrupt).
cv::Mat loadGrayMat(const std::filesystem::path& path);

/// Copies a CV_8UC1 matrix into an owning vsr::GrayImage.
GrayImage toGrayImage(const cv::Mat& mat);

/// A cv::Mat header over a GrayImage's pixels (no copy; the image must outlive it).
cv::Mat asMat(const GrayImage& image);

}  // namespace vsr::test
