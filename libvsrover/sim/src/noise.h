// SPDX-License-Identifier: GPL-2.0-or-later
// Smooth value noise in two and three dimensions (relief of features, albedo variation of the
// ground): deterministic for a seed, values in about [-1, 1], unit lattice spacing.
#pragma once

#include <cmath>
#include <cstdint>

#include "random.h"

namespace vsr::sim::detail {

inline double latticeValue(std::uint64_t seed, long i, long j, long k) {
  const std::uint64_t h = hashSeed(seed, (static_cast<std::uint64_t>(i) * 0x9E3779B1ULL) ^
                                             (static_cast<std::uint64_t>(j) * 0x85EBCA77ULL << 1) ^
                                             (static_cast<std::uint64_t>(k) * 0xC2B2AE3DULL << 2));
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

inline double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

inline double valueNoise3(std::uint64_t seed, double x, double y, double z) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const double fz = std::floor(z);
  const long i = static_cast<long>(fx);
  const long j = static_cast<long>(fy);
  const long k = static_cast<long>(fz);
  const double tx = fade(x - fx);
  const double ty = fade(y - fy);
  const double tz = fade(z - fz);
  double c[2][2];
  for (int b = 0; b < 2; ++b) {
    for (int a = 0; a < 2; ++a) {
      const double v0 = latticeValue(seed, i, j + a, k + b);
      const double v1 = latticeValue(seed, i + 1, j + a, k + b);
      c[b][a] = v0 + tx * (v1 - v0);
    }
  }
  const double y0 = c[0][0] + ty * (c[0][1] - c[0][0]);
  const double y1 = c[1][0] + ty * (c[1][1] - c[1][0]);
  return y0 + tz * (y1 - y0);
}

/// Three octaves of value noise; \p scale is the wavelength of the first octave.
inline double fractalNoise3(std::uint64_t seed, double x, double y, double z, double scale) {
  double sum = 0.0;
  double amp = 1.0;
  double f = 1.0 / scale;
  double norm = 0.0;
  for (int o = 0; o < 3; ++o) {
    sum += amp * valueNoise3(seed + static_cast<std::uint64_t>(o), x * f, y * f, z * f);
    norm += amp;
    amp *= 0.5;
    f *= 2.0;
  }
  return sum / norm;
}

}  // namespace vsr::sim::detail
