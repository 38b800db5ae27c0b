// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Textures of the simulated world: real images from the Debian data packages (skimage's gravel,
/// grass, moon, brick...) or procedural noise, adjusted in mean and contrast, and mip-mapped
/// for filtered rendering.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vsrover/core/data_path.h"
#include "vsrover/core/image.h"

namespace vsr::sim {

/// Where the pixels of a texture come from and how they are adjusted.
struct TextureSpec {
  /// Image file (PNG, PGM, JPEG, ...: read by vsrover/imageio), resolved with a DataPath; empty:
  /// the texture is procedural.
  std::string file;
  /// Kind of procedural texture when file is empty: "fbm" (fractal value noise: sand, soil),
  /// "cells" (cellular noise: cobbles, cracked rock), "flat" (uniform grey with faint noise: a
  /// weak texture), "stripes" (painted metal with bolts and rust: vehicles).
  std::string procedural = "fbm";
  /// Side of the texture in texels, a power of two in [8, 2048]. File images are resampled
  /// (area average, or bilinear when enlarging) to this size. Default 512.
  int size = 512;
  /// Mean grey after adjustment, in [0, 255]; a negative value keeps the source's mean.
  double mean = -1.0;
  /// Deviations from the mean are multiplied by this (>= 0; 1 keeps the source's contrast).
  double contrast = 1.0;
  /// Procedural: period of the coarsest noise octave in texels (>= 2, <= size). Default 64.
  double scale = 64.0;
  /// Procedural: number of noise octaves (1 .. 10). Default 5.
  int octaves = 5;
  /// Procedural: seed of the noise.
  std::uint64_t seed = 1;
  /// File images: make the image tile without visible seams by cross-fading it with copies
  /// shifted by half its size (contrast preserved). Procedural textures tile anyway. Default true.
  bool seamless = true;
  /// Removes brightness variations longer than this many texels (a high-pass: the image minus
  /// its box-blurred self, contrast restored), so a tiled texture shows no lattice at a distance
  /// where single texels blur away. 0 (default): off; the ground material uses 32.
  int highpass = 0;

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
  friend bool operator==(const TextureSpec&, const TextureSpec&) = default;
};

/// The pixels of \p spec (file resolved with \p path), size x size, adjusted.
/// \throws vsr::IoError for a missing or unreadable file; vsr::InvalidArgument for a bad spec.
GrayImage makeTextureImage(const TextureSpec& spec, const DataPath& path);

/// Makes \p img tile seamlessly: a variance-preserving cross-fade of the image with its copies
/// shifted by half the width and/or height, weighted so each edge shows the interior of a copy.
GrayImage makeSeamless(const GrayImage& img);

/// \p img minus its wrap-around box blur of half-width \p radius, rescaled to the original
/// standard deviation around the original mean (see TextureSpec::highpass).
GrayImage highpassImage(const GrayImage& img, int radius);

/// Resamples \p src to \p width x \p height (area average when shrinking, bilinear when
/// enlarging; sizes > 0).
GrayImage resampleImage(const GrayImage& src, int width, int height);

/// A mip-mapped, tiling (wrap-around) grey texture.
///
/// Level 0 is the image itself; level k + 1 averages 2x2 texels of level k, down to 1 texel on
/// the short side. Each level is also stored "packed": entry (x, y) holds the four texels a
/// bilinear lookup at (x, y) needs, (x, y), (x+1, y), (x, y+1), (x+1, y+1) (wrapped), in the
/// bytes 0..3 of one 32-bit word, so the renderer reads one word per lookup.
///
/// Texture coordinates (s, t) are in level-0 texels; texel (x, y) has its centre at
/// (x + 0.5, y + 0.5).
class MipTexture {
 public:
  MipTexture() = default;
  /// \throws vsr::SizeError unless both sides are powers of two >= 2 (and <= 4096).
  explicit MipTexture(const GrayImage& image);

  [[nodiscard]] int levels() const { return static_cast<int>(levels_.size()); }
  [[nodiscard]] const GrayImage& level(int l) const { return levels_[static_cast<std::size_t>(l)]; }
  /// The packed words of level \p l (width(l) * height(l) entries, row-major).
  [[nodiscard]] const std::uint32_t* packed(int l) const {
    return packed_.data() + offsets_[static_cast<std::size_t>(l)];
  }
  /// All levels' packed words, level after level; level l starts at levelOffset(l).
  [[nodiscard]] const std::uint32_t* packedAll() const { return packed_.data(); }
  [[nodiscard]] std::uint32_t levelOffset(int l) const {
    return offsets_[static_cast<std::size_t>(l)];
  }
  [[nodiscard]] int width(int l = 0) const { return level(l).width(); }
  [[nodiscard]] int height(int l = 0) const { return level(l).height(); }
  /// Mean grey of the texture.
  [[nodiscard]] double mean() const { return mean_; }

  /// Bilinear lookup of level \p l at level-0 texel coordinates (s, t), wrapping.
  [[nodiscard]] double sampleBilinear(double s, double t, int l) const;
  /// Trilinear lookup: blend of the two levels around \p lod (clamped to the available levels).
  [[nodiscard]] double sampleTrilinear(double s, double t, double lod) const;

 private:
  std::vector<GrayImage> levels_;
  std::vector<std::uint32_t> packed_;
  std::vector<std::uint32_t> offsets_;
  double mean_ = 0.0;
};

}  // namespace vsr::sim
