// SPDX-License-Identifier: GPL-2.0-or-later
// Scalar span kernel: the reference for the vector kernels, and the portable build's kernel.
#include <algorithm>
#include <cmath>

#include "raster_impl.inl"

namespace vsr::sim::detail {

long rasterScalar(const Triangle& tri, const Frame& frame) {
  return walkTriangle(tri, frame,
                      [&](const SpanStart& st, int count, std::uint8_t* color, float* depth) {
                        shadeScalar(tri, st, 0, count, color, depth);
                      });
}

void exposeRowScalar(const std::uint8_t* in, const std::int16_t* noise, int count, float gain,
                     float offset, std::uint8_t* out) {
  for (int i = 0; i < count; ++i) {
    const float v = static_cast<float>(in[i]) * gain + offset +
                    static_cast<float>(noise[i]) * (1.0F / 16.0F) + 0.5F;
    out[i] = static_cast<std::uint8_t>(static_cast<int>(std::min(std::max(v, 0.0F), 255.0F)));
  }
}

void skyRowScalar(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon,
                  float zenith) {
  const float span = zenith - horizon;
  for (int c = 0; c < count; ++c) {
    const float e = std::min(std::max(e0 + de * static_cast<float>(c), 0.0F), 1.0F);
    const float v = horizon + span * e + 0.5F;  // >= 0: truncation rounds, as cvttps
    color[c] = static_cast<std::uint8_t>(static_cast<int>(v));
    depth[c] = 0.0F;
  }
}

}  // namespace vsr::sim::detail
