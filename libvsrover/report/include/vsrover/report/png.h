// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Writing images as PNG files (lossless; 8-bit grey or 8-bit RGB). Parent folders are
/// created; the file name's extension is not looked at (the content is always PNG).
#pragma once

#include <filesystem>

#include "vsrover/core/image.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report {

/// Writes a grey image as an 8-bit grey PNG.
/// \throws vsr::InvalidArgument for an empty view; vsr::IoError naming the path when the file
/// cannot be written.
void saveGray(const std::filesystem::path& path, GrayView image);
/// Same for a whole GrayImage (which must not be empty).
void saveGray(const std::filesystem::path& path, const GrayImage& image);

/// Writes a colour image as an 8-bit RGB PNG.
/// \throws vsr::InvalidArgument for an empty image; vsr::IoError naming the path on failure.
void saveRgb(const std::filesystem::path& path, const RgbImage& image);

/// A grey image as a colour image (r = g = b).
RgbImage toRgb(GrayView image);

}  // namespace vsr::report
