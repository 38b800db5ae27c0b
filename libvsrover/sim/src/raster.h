// SPDX-License-Identifier: GPL-2.0-or-later
// Private interface between the renderer's setup code (renderer.cpp) and its span kernels
// (raster_scalar.cpp, raster_avx2.cpp). A triangle arrives in screen coordinates with its
// attributes as planes over the image; the kernel walks its rows and shades the spans.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vsr::sim::detail {

/// A mip-mapped texture as the kernels read it: all levels' packed 2x2 neighbourhoods in one
/// array (see MipTexture), level L of size max(1, W >> L) x max(1, H >> L).
struct TexInfo {
  const std::uint32_t* texels = nullptr;
  std::uint32_t offsets[16] = {};  ///< Start of each level in texels.
  int log2w = 0;                   ///< log2 of the level-0 width and height.
  int log2h = 0;
  int maxLevel = 0;  ///< Last level.
};

/// An attribute that is linear over the screen: value(c, r) = c0 + dx * c + dy * r.
struct Plane {
  float c0 = 0.0F;
  float dx = 0.0F;
  float dy = 0.0F;
};

/// How a triangle's texels are filtered.
enum class Mode : int {
  kTrilinear = 0,  ///< Blend of the two levels around the pixel's level (within the band).
  kBilinear = 1,   ///< Nearest level, bilinear.
  kNearest = 2,    ///< One texel of level 0 (no mip-mapping).
};

/// A triangle ready for the kernel.
struct Triangle {
  float x[3] = {};  ///< Screen columns of the vertices.
  float y[3] = {};  ///< Screen rows of the vertices.
  Plane w;          ///< 1 / Z.
  Plane s;          ///< s / Z (level-0 texels).
  Plane t;          ///< t / Z.
  Plane h;          ///< shade / Z.
  /// Mip level (bias included, not clamped), linear over the screen between its values at the
  /// vertices, where it is computed from the exact screen derivatives of s and t.
  Plane lod;
  const TexInfo* tex = nullptr;
  float bandC0 = 0.0F;  ///< Trilinear band: blend = clamp((frac - bandC0) * bandK, 0, 1).
  float bandK = 1.0F;
  Mode mode = Mode::kTrilinear;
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
long rasterAvx2(const Triangle& tri, const Frame& frame);    // x86-64 builds only
long rasterAvx512(const Triangle& tri, const Frame& frame);  // x86-64 builds only

/// The kernel for a RasterKernel value (raster_table_*.cpp); nullptr when not built in.
RasterFn rasterFunction(int kernel);
/// Whether the CPU runs kernel (1 = scalar, 2 = AVX2, 3 = AVX-512 F+BW+VL).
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
using SkyRowFn = void (*)(std::uint8_t* color, float* depth, int count, float e0, float de,
                          float horizon, float zenith);
void skyRowScalar(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon,
                  float zenith);
void skyRowAvx2(std::uint8_t* color, float* depth, int count, float e0, float de, float horizon,
                float zenith);  // x86-64 builds only
/// The sky row function for a kernel (1 = scalar, 2 = AVX2); nullptr when not built in.
SkyRowFn skyRowFunction(int kernel);

/// The sensor row function for a kernel (1 = scalar, 2 = AVX2); nullptr when not built in.
ExposeFn exposeFunction(int kernel);

}  // namespace vsr::sim::detail
