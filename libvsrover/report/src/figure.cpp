// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/figure.h"

#include "canvas.h"
#include "plot_renderer.h"
#include "png_mat.h"

#include "vsrover/core/error.h"

namespace vsr::report {

Figure::Figure(int rows, int cols, std::string title)
    : rows_(rows), cols_(cols), title_(std::move(title)) {
  if (rows < 1 || rows > kMaxCells || cols < 1 || cols > kMaxCells) {
    throw InvalidArgument("Figure: grid " + std::to_string(rows) + " x " + std::to_string(cols) +
                          " must have 1 .. " + std::to_string(kMaxCells) + " rows and columns");
  }
  cells_.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
}

std::size_t Figure::index(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) {
    throw InvalidArgument("Figure: cell (" + std::to_string(row) + ", " + std::to_string(col) +
                          ") is outside the " + std::to_string(rows_) + " x " +
                          std::to_string(cols_) + " grid");
  }
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) +
         static_cast<std::size_t>(col);
}

Plot& Figure::at(int row, int col) {
  std::optional<Plot>& cell = cells_[index(row, col)];
  if (!cell) cell.emplace();
  return *cell;
}

Figure& Figure::set(int row, int col, Plot plot) {
  cells_[index(row, col)] = std::move(plot);
  return *this;
}

bool Figure::has(int row, int col) const {
  return cells_[index(row, col)].has_value();
}

Figure& Figure::title(std::string text) {
  title_ = std::move(text);
  return *this;
}

Size Figure::imageSize(Size cellSize) const {
  return Size{cols_ * cellSize.width,
              rows_ * cellSize.height + (title_.empty() ? 0 : kTitleHeight)};
}

Rect Figure::cellRect(int row, int col, Size cellSize) const {
  (void)index(row, col);
  return Rect{col * cellSize.width, (title_.empty() ? 0 : kTitleHeight) + row * cellSize.height,
              cellSize.width, cellSize.height};
}

RgbImage Figure::renderImage(Size cellSize) const {
  Plot::validateSize(cellSize);
  const Size total = imageSize(cellSize);
  if (total.width > Plot::kMaxSize.width || total.height > Plot::kMaxSize.height) {
    throw InvalidArgument("Figure: " + std::to_string(rows_) + " x " + std::to_string(cols_) +
                          " cells of " + toString(cellSize) + " make a " + toString(total) +
                          " image, larger than " + toString(Plot::kMaxSize));
  }
  RgbImage image(total.width, total.height, colors::kWhite);
  detail::Canvas page(detail::asMat(image));
  if (!title_.empty()) {
    page.text(title_, {total.width / 2.0, kTitleHeight / 2.0}, detail::Font{0.8, 2},
              Rgb{35, 35, 35}, detail::HAlign::kCenter, detail::VAlign::kCenter);
  }
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const std::optional<Plot>& cell = cells_[index(r, c)];
      if (!cell) continue;
      const Rect cr = cellRect(r, c, cellSize);
      detail::Canvas panel(page.mat()(cv::Rect(cr.x, cr.y, cr.width, cr.height)));
      detail::renderPlot(*cell, cell->layout(cellSize), panel);
    }
  }
  return image;
}

void Figure::save(const std::filesystem::path& path, Size cellSize) const {
  RgbImage image = renderImage(cellSize);
  detail::writePng(path, detail::asMat(image));
}

}  // namespace vsr::report
