// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The simulator's own renderer: a scanline rasteriser of textured triangles with a z-buffer,
/// perspective-correct texture coordinates and mip-mapped (trilinear) filtering, written for
/// speed (no allocation per frame once warmed up, no virtual calls per pixel, AVX-512 and
/// AVX2 span kernels picked at run time, and a scalar kernel giving the same pixels).
///
/// What it draws: the terrain grid as a mesh whose level of detail follows the distance (cells
/// no larger than a fraction of their distance, height error below a pixel, neighbouring
/// chunks stitched so no cracks open), the rocks (two levels of detail), the visible features,
/// and a sky gradient behind everything. Output is "radiance": the 8-bit scene brightness before
/// the sensor (gain, offset, noise: see exposeImage()), plus inverse depth per pixel.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include "vsrover/core/image.h"
#include "vsrover/sim/camera.h"
#include "vsrover/sim/world.h"

namespace vsr::sim {

/// Span kernel of the renderer (all give identical pixels).
enum class RasterKernel { kAuto, kScalar, kAvx2, kAvx512 };
/// "auto", "scalar", "avx2", "avx512".
const char* rasterKernelName(RasterKernel kernel);
/// Whether this CPU can run \p kernel (kAuto and kScalar always).
bool rasterKernelAvailable(RasterKernel kernel);

/// Renderer settings.
struct RenderOptions {
  /// Texture filtering.
  enum class Filter {
    kTrilinear,  ///< Bilinear in the two mip levels around the footprint, blended (default).
    kBilinear,   ///< Bilinear in the nearest mip level (cheaper; bands where levels change).
    kNearest,    ///< One texel of level 0, no mip-mapping: aliases; for comparison only.
  };
  Filter filter = Filter::kTrilinear;
  /// Trilinear: the share of each mip interval over which the two levels are blended (0 .. 1);
  /// outside it one level is used alone (one lookup instead of two). 1: always blend. Default
  /// 0.5 (as GPUs' "brilinear" filtering; the blend stays continuous).
  double trilinearBand = 0.5;
  /// Added to the mip level (negative: sharper, more aliasing). Range [-2, 4]. Default 0.
  double lodBias = 0.0;
  /// The mip level follows the larger texture footprint axis divided by at most this factor
  /// (1: isotropic, blurs oblique ground; larger: sharper oblique ground, more aliasing along
  /// the compressed axis). Range [1, 16]. Default 2.
  double maxAnisotropy = 2.0;
  /// Near clipping distance in metres (0.001 .. 1). Default 0.05.
  double nearClip = 0.05;
  /// Terrain level of detail: a cell may be at most this fraction of its distance (0.01 .. 1).
  /// Keeps the mip level nearly constant over each triangle. Default 0.12.
  double terrainCellRatio = 0.12;
  /// Terrain level of detail: height error of a coarser cell, in pixels (0.1 .. 20). Default 2.
  double terrainErrorPixels = 2.0;
  /// Rocks whose image radius is below this many pixels are not drawn (0 .. 10). Default 0.5.
  double rockMinPixels = 0.5;
  /// Span kernel. Default kAuto: the widest the CPU has (AVX-512, AVX2, scalar).
  RasterKernel kernel = RasterKernel::kAuto;

  /// \throws vsr::InvalidArgument naming the field and its range (also an unavailable kernel).
  void validate() const;
};

/// Counts from the last render() call.
struct RenderStats {
  long trianglesSubmitted = 0;  ///< Triangles of the meshes considered (after mesh culling).
  long trianglesDrawn = 0;      ///< Triangles that reached the rasteriser.
  long pixelsCovered = 0;       ///< Pixels inside drawn triangles (before the depth test).
  int chunksDrawn = 0;          ///< Terrain chunks in view.
  int rocksDrawn = 0;           ///< Rock meshes drawn.
};

/// What render() produces: radiance (8-bit scene brightness) and inverse depth per pixel.
class RenderTarget {
 public:
  RenderTarget() = default;
  /// Allocates for \p width x \p height (no-op when already that size).
  void resize(int width, int height);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// The radiance image (valid until the next resize()).
  [[nodiscard]] GrayView radiance() const { return GrayView(color_.data(), width_, height_); }
  /// 1 / Z (camera-frame depth) at pixel (x, y); 0 where only sky was drawn.
  [[nodiscard]] float inverseDepth(int x, int y) const {
    return depth_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(x)];
  }
  /// Z at pixel (x, y) in metres; +infinity for sky.
  [[nodiscard]] double depth(int x, int y) const;

  // Raw buffers for the renderer (rows contiguous, padded at the end for vector loads).
  [[nodiscard]] std::uint8_t* colorData() { return color_.data(); }
  [[nodiscard]] float* depthData() { return depth_.data(); }
  [[nodiscard]] const std::uint8_t* colorData() const { return color_.data(); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> color_;
  std::vector<float> depth_;
};

/// Renders views of one World. Keeps scratch buffers between calls: use one per thread.
class Renderer {
 public:
  /// \throws vsr::InvalidArgument for invalid options. The world must outlive the renderer.
  explicit Renderer(const World& world, const RenderOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  [[nodiscard]] const RenderOptions& options() const;
  /// The kernel actually used (kAuto resolved).
  [[nodiscard]] RasterKernel kernel() const;

  /// Renders the world seen by a camera at pose \p cMw (camera <- world) with intrinsics
  /// \p camera into \p target (resized to the camera's image).
  void render(const vpHomogeneousMatrix& cMw, const CameraIntrinsics& camera, RenderTarget& target);

  [[nodiscard]] const RenderStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What the camera's sensor does to the radiance: out = gain * radiance + offset + noise,
/// rounded and clipped to [0, 255]. Noise is zero-mean Gaussian with standard deviation
/// \p noiseSigma grey levels, drawn from \p seed (same seed, same noise). \p out is resized.
/// \throws vsr::InvalidArgument for a negative gain or sigma.
void exposeImage(GrayView radiance, double gain, double offset, double noiseSigma,
                 std::uint64_t seed, GrayImage& out);

}  // namespace vsr::sim
