// SPDX-License-Identifier: GPL-2.0-or-later
// JPEG encoding of what comes down the link, and the template window cut from a downlinked
// image (private to the layer; OpenCV stays out of the public headers).
#pragma once

#include <string>

#include "vsrover/core/image.h"

namespace vsr::console::detail {

/// \p image as JPEG of \p quality (10 .. 100); empty for an empty image.
[[nodiscard]] std::string encodeJpeg(const GrayImage& image, int quality);

/// The \p width x \p height window of JPEG \p jpeg centred on pixel (\p u, \p v), clipped to
/// the image, as JPEG (quality 90); empty when \p jpeg is refused (truncated, corrupt, over the
/// default budget of vsrover/imageio/image_file.h) or the window misses it.
[[nodiscard]] std::string cropJpeg(const std::string& jpeg, double u, double v, int width,
                                   int height);

}  // namespace vsr::console::detail
