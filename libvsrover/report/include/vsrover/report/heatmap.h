// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Scalar fields (correlation surfaces, error maps) as colour pictures with a colour bar.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/core/image.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report {

/// Perceptually uniform colour maps (dark = low, light = high); kGray for grey print.
enum class Colormap { kViridis, kCividis, kInferno, kMagma, kGray };

/// A cross drawn on a heatmap, e.g. at the best and second correlation peaks.
struct HeatmapMarker {
  Point2d at;                  ///< Cell coordinates (column, row; integer values at cell centres).
  std::string label;           ///< Text beside the cross (may be empty).
  Rgb color = colors::kWhite;  ///< Cross colour (drawn over a black outline).
};

/// How a heatmap looks.
struct HeatmapOptions {
  std::string title;       ///< Above the map (empty: none).
  std::string valueLabel;  ///< Caption of the colour bar (empty: none).
  Colormap colormap = Colormap::kViridis;
  /// Cell size in pixels (nearest-neighbour upscaling), 1 .. 64; 0 (default): the largest factor
  /// that keeps the longer side <= 480 pixels (at least 1).
  int scale = 0;
  /// Value at the bottom / top of the colour map. Default: the smallest / largest finite value.
  /// Cells beyond a fixed bound take the end colour and a note says how many there are.
  std::optional<double> minValue;
  std::optional<double> maxValue;
  bool colorBar = true;                ///< Draw the colour bar with value labels.
  std::vector<HeatmapMarker> markers;  ///< Crosses to draw.

  /// \throws vsr::InvalidArgument for a scale outside 0 .. 64, non-finite bounds or
  /// minValue >= maxValue.
  void validate() const;
};

/// A rendered heatmap and where its cells landed.
struct RenderedHeatmap {
  RgbImage image;       ///< The picture.
  Rect cells;           ///< Pixels covered by the cells.
  int scale = 1;        ///< Pixels per cell.
  double minValue = 0;  ///< Value mapped to the lowest colour.
  double maxValue = 1;  ///< Value mapped to the highest colour.
  int outOfRange = 0;   ///< Cells beyond a fixed bound (drawn with the end colour).
  int missing = 0;      ///< Non-finite cells (drawn grey).

  /// Pixel at the centre of cell (column, row) \p cell.
  [[nodiscard]] Point2d toPixel(Point2d cell) const {
    return Point2d{cells.x + (cell.x + 0.5) * scale - 0.5, cells.y + (cell.y + 0.5) * scale - 0.5};
  }
};

/// Renders \p values (non-empty). Non-finite cells are drawn grey and counted.
/// \throws vsr::InvalidArgument for an empty image or invalid options.
RenderedHeatmap renderHeatmap(const Image<double>& values, const HeatmapOptions& options = {});
RenderedHeatmap renderHeatmap(const Image<float>& values, const HeatmapOptions& options = {});
RenderedHeatmap renderHeatmap(const Image<std::int32_t>& values,
                              const HeatmapOptions& options = {});

/// Renders and writes a PNG (vsr::IoError naming the path on failure).
void saveHeatmap(const std::filesystem::path& path, const Image<double>& values,
                 const HeatmapOptions& options = {});
void saveHeatmap(const std::filesystem::path& path, const Image<float>& values,
                 const HeatmapOptions& options = {});
void saveHeatmap(const std::filesystem::path& path, const Image<std::int32_t>& values,
                 const HeatmapOptions& options = {});

}  // namespace vsr::report
