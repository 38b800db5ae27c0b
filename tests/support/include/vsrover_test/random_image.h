// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Uniform random grey images for unit tests that compare an implementation with a reference
/// (header-only and OpenCV-free, so the embedded-core build's tests can use it too).
#pragma once

#include <cstdint>
#include <random>

#include "vsrover/core/image.h"

namespace vsr::test {

/// A \p w x \p h image of independent uniform grey levels 0..255, the same for the same \p seed.
inline GrayImage randomImage(int w, int h, unsigned seed) {
  GrayImage img(w, h);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 255);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) img(x, y) = static_cast<std::uint8_t>(d(rng));
  }
  return img;
}

}  // namespace vsr::test
