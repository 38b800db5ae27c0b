// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Views of ViSP images as vsr::GrayView (no copy). Header-only: including it needs ViSP's
/// headers on the include path (vsrover::vsrover provides them); signal/ itself does not.
#pragma once

#include <visp3/core/vpImage.h>

#include "vsrover/core/image.h"

namespace vsr {

/// A view of \p I's pixels; \p I must outlive the view and must not be empty.
inline GrayView view(const vpImage<unsigned char>& I) {
  return GrayView(I.bitmap, static_cast<int>(I.getWidth()), static_cast<int>(I.getHeight()),
                  static_cast<std::ptrdiff_t>(I.getWidth()));
}

}  // namespace vsr
