// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Sign images as pictures: sign 1 white, sign 0 black, weak pixels mid-grey.
#pragma once

#include <filesystem>

#include "vsrover/core/image.h"
#include "vsrover/signal/sign_image.h"

namespace vsr::report {

/// Grey level of a pixel with sign 1, sign 0 and a weak pixel (when the image has a weak mask).
inline constexpr std::uint8_t kSignOneGray = 255;
inline constexpr std::uint8_t kSignZeroGray = 0;
inline constexpr std::uint8_t kWeakGray = 128;

/// Largest upscaling factor accepted.
inline constexpr int kMaxSignScale = 64;

/// A picture of \p signs, each sign pixel a \p scale x \p scale block (nearest neighbour), so a
/// 128x120 sign image at scale 4 is 512x480.
/// \throws vsr::InvalidArgument for an empty image or a scale outside 1 .. kMaxSignScale.
GrayImage renderSignImage(const SignImage& signs, int scale = 4);

/// Writes renderSignImage(signs, scale) as PNG (vsr::IoError naming the path on failure).
void saveSignImage(const std::filesystem::path& path, const SignImage& signs, int scale = 4);

}  // namespace vsr::report
