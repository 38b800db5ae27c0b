// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Several plots on one page, in a grid, written as one PNG.
///
/// \code
///   vsr::report::Figure fig(2, 1, "Stereo calibration");
///   fig.at(0, 0).title("disparity vs range").xlabel("range [m]").points("targets", r, d);
///   fig.at(1, 0).title("residuals").xlabel("range [m]").points("residual", r, res);
///   fig.save("out/calibration.png");          // each panel 900x560
/// \endcode
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/report/plot.h"
#include "vsrover/report/rgb_image.h"

namespace vsr::report {

/// A rows x cols grid of plots with an optional page title. Cells never set stay blank.
class Figure {
 public:
  static constexpr int kMaxCells = 16;  ///< Largest number of rows, and of columns.
  static constexpr int kTitleHeight =
      44;  ///< Height of the page-title band (when there is a title).

  /// \throws vsr::InvalidArgument unless 1 <= rows, cols <= kMaxCells.
  Figure(int rows, int cols, std::string title = {});

  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] int cols() const { return cols_; }

  /// The plot in cell (row, col), created empty on first use.
  /// \throws vsr::InvalidArgument naming the cell when it lies outside the grid.
  Plot& at(int row, int col);
  /// Puts \p plot in cell (row, col).
  Figure& set(int row, int col, Plot plot);
  /// Whether cell (row, col) holds a plot.
  [[nodiscard]] bool has(int row, int col) const;
  Figure& title(std::string text);

  /// Image size for panels of \p cellSize: cols * width x rows * height (+ title band).
  [[nodiscard]] Size imageSize(Size cellSize = kDefaultPlotSize) const;
  /// Where cell (row, col) lies in the rendered image.
  [[nodiscard]] Rect cellRect(int row, int col, Size cellSize = kDefaultPlotSize) const;
  /// Renders every panel at \p cellSize (vsr::InvalidArgument like Plot::layout()).
  [[nodiscard]] RgbImage renderImage(Size cellSize = kDefaultPlotSize) const;
  /// Renders and writes a PNG (vsr::IoError naming the path on failure).
  void save(const std::filesystem::path& path, Size cellSize = kDefaultPlotSize) const;

 private:
  [[nodiscard]] std::size_t index(int row, int col) const;

  int rows_;
  int cols_;
  std::string title_;
  std::vector<std::optional<Plot>> cells_;
};

}  // namespace vsr::report
