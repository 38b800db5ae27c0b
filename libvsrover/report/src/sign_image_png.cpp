// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/sign_image_png.h"

#include <algorithm>

#include "vsrover/core/error.h"
#include "vsrover/report/png.h"

namespace vsr::report {

GrayImage renderSignImage(const SignImage& signs, int scale) {
  if (signs.empty()) throw InvalidArgument("renderSignImage: the sign image is empty");
  if (scale < 1 || scale > kMaxSignScale) {
    throw InvalidArgument("renderSignImage: scale " + std::to_string(scale) + " is outside 1 .. " +
                          std::to_string(kMaxSignScale));
  }
  GrayImage out(signs.width() * scale, signs.height() * scale);
  for (int y = 0; y < signs.height(); ++y) {
    std::uint8_t* first = out.row(y * scale);
    for (int x = 0; x < signs.width(); ++x) {
      const std::uint8_t g = signs.weak(x, y)   ? kWeakGray
                             : signs.sign(x, y) ? kSignOneGray
                                                : kSignZeroGray;
      for (int k = 0; k < scale; ++k) first[x * scale + k] = g;
    }
    for (int k = 1; k < scale; ++k) {
      std::copy(first, first + out.width(), out.row(y * scale + k));
    }
  }
  return out;
}

void saveSignImage(const std::filesystem::path& path, const SignImage& signs, int scale) {
  saveGray(path, renderSignImage(signs, scale));
}

}  // namespace vsr::report
