// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Reading and writing 8-bit grey image files (PNG, JPEG, PGM, ... whatever OpenCV reads) for
/// the stereo tools, without exposing OpenCV types.
#pragma once

#include <filesystem>

#include "vsrover/core/image.h"

namespace vsr {

/// Reads \p path as 8-bit grey (colour images are converted).
/// \throws vsr::IoError naming the file when it is missing or not a readable image.
[[nodiscard]] GrayImage readGrayImage(const std::filesystem::path& path);

/// Writes \p image to \p path (format from the extension; PNG at the highest compression).
/// \throws vsr::IoError naming the file when it cannot be written.
void writeGrayImage(const std::filesystem::path& path, const GrayView& image);

}  // namespace vsr
