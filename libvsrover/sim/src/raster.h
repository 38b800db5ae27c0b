// SPDX-License-Identifier: GPL-2.0-or-later
// Private interface between the renderer's setup code (renderer.cpp) and its span kernels
// (raster_scalar.cpp, raster_avx2.cpp). A triangle arrives in screen coordinates with its
// attributes as planes over the image; the kernel walks its rows and shades the spans.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vsr::sim::detail {

/// One mip level as the kernels read it.
struct TexLevel {
  const std::uint32_t* texels = nullptr;  ///< Packed 2x2 neighbourhoods (see MipTexture).
  std::uint32_t wmask = 0;                ///< width - 1 (width a power of two).
  std::uint32_t hmask = 0;                ///< height - 1.
  std::uint32_t wshift = 0;               ///< log2(width).
  float scale = 1.0F;                     ///< 2^-level: level-0 texels to this level's texels.
};

/// An attribute that is linear over the screen: value(c, r) = c0 + dx * c + dy * r.
struct Plane {
  float c0 = 0.0F;
  float dx = 0.0F;
  float dy = 0.0F;
};

/// How a triangle's texels are filtered.
enum class Mode : int {
  kBilinear = 0,   ///< Level a only.
  kTrilinear = 1,  ///< Levels a and b, b weighted by blend.
  kNearest = 2,    ///< One texel of level a.
};

/// A triangle ready for the kernel.
struct Triangle {
  float x[3];  ///< Screen columns of the vertices.
  float y[3];  ///< Screen rows of the vertices.
  Plane w;     ///< 1 / Z.
  Plane s;     ///< s / Z (level-0 texels).
  Plane t;     ///< t / Z.
  Plane h;     ///< shade / Z.
  TexLevel a;
  TexLevel b;
  float blend = 0.0F;
  Mode mode = Mode::kBilinear;
};

/// Where the kernel draws.
struct Frame {
  std::uint8_t* color = nullptr;  ///< Row-major, stride = width, padded by >= 32 bytes.
  float* depth = nullptr;         ///< Row-major, stride = width, padded by >= 32 floats.
  int width = 0;
  int height = 0;
};

/// Draws one triangle; returns the number of pixels covered (before the depth test).
using RasterFn = long (*)(const Triangle& tri, const Frame& frame);

long rasterScalar(const Triangle& tri, const Frame& frame);
long rasterAvx2(const Triangle& tri, const Frame& frame);  // x86-64 builds only

/// The kernel for a RasterKernel value (raster_table_*.cpp); nullptr when not built in.
RasterFn rasterFunction(int kernel);
/// Whether the CPU runs kernel (1 = scalar, 2 = AVX2).
bool rasterCpuSupports(int kernel);

/// out = clamp(round(gain * in + offset + noise)), one row; noise in 1/16 grey levels.
using ExposeFn = void (*)(const std::uint8_t* in, const std::int16_t* noise, int count, float gain,
                          float offset, std::uint8_t* out);
void exposeRowScalar(const std::uint8_t* in, const std::int16_t* noise, int count, float gain,
                     float offset, std::uint8_t* out);
void exposeRowAvx2(const std::uint8_t* in, const std::int16_t* noise, int count, float gain,
                   float offset, std::uint8_t* out);  // x86-64 builds only
/// Fills one row with sky: color[c] = horizon + (zenith - horizon) * clamp(e0 + de * c, 0, 1)
/// (rounded), depth[c] = 0.
using SkyRowFn = void (*)(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon,
                          float zenith);
void skyRowScalar(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon, float zenith);
void skyRowAvx2(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon,
                float zenith);  // x86-64 builds only
/// The sky row function for a kernel (1 = scalar, 2 = AVX2); nullptr when not built in.
SkyRowFn skyRowFunction(int kernel);

/// The sensor row function for a kernel (1 = scalar, 2 = AVX2); nullptr when not built in.
ExposeFn exposeFunction(int kernel);

}  // namespace vsr::sim::detail
