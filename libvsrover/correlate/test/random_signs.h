// SPDX-License-Identifier: GPL-2.0-or-later
// Test helper: sign images with random bits, and the per-bit reference correlator.
#pragma once

#include <cstdint>
#include <random>

#include "vsrover/correlate/sign_template.h"
#include "vsrover/signal/sign_image.h"

namespace vsr::testing {

inline SignImage randomSigns(Size size, unsigned seed, bool weak = false) {
  SignImage s(size, weak, SignImageInfo{size, DogOptions{}, 1.0});
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(0.5);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      s.setSign(x, y, coin(rng));
      if (weak) s.setWeak(x, y, coin(rng) && coin(rng));
    }
  }
  return s;
}

// Score with the template's top-left pixel at (x0, y0), one bit at a time.
inline int naiveScore(const SignTemplate& t, const SignImage& img, int x0, int y0) {
  int agree = 0;
  for (int y = 0; y < t.height(); ++y) {
    for (int x = 0; x < t.width(); ++x) agree += t.sign(x, y) == img.sign(x0 + x, y0 + y) ? 1 : 0;
  }
  return agree;
}

}  // namespace vsr::testing
