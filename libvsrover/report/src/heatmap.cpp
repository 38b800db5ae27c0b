// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/heatmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "canvas.h"
#include "png_mat.h"

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/report/ticks.h"

namespace vsr::report {
namespace {

constexpr Rgb kMissing{150, 150, 150};
constexpr int kMargin = 12;
constexpr int kBarWidth = 18;
constexpr int kAutoSide = 480;

template <class T>
Image<double> toDouble(const Image<T>& in) {
  Image<double> out(in.width(), in.height());
  for (int y = 0; y < in.height(); ++y) {
    for (int x = 0; x < in.width(); ++x) out(x, y) = static_cast<double>(in(x, y));
  }
  return out;
}

// RGB colours of colour-map indices 0 .. 255 (index i of the returned 1 x 256 matrix).
cv::Mat colormapTable(Colormap map) {
  cv::Mat index(1, 256, CV_8UC1);
  for (int i = 0; i < 256; ++i) index.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
  cv::Mat bgr;
  switch (map) {
    case Colormap::kViridis: cv::applyColorMap(index, bgr, cv::COLORMAP_VIRIDIS); break;
    case Colormap::kCividis: cv::applyColorMap(index, bgr, cv::COLORMAP_CIVIDIS); break;
    case Colormap::kInferno: cv::applyColorMap(index, bgr, cv::COLORMAP_INFERNO); break;
    case Colormap::kMagma: cv::applyColorMap(index, bgr, cv::COLORMAP_MAGMA); break;
    case Colormap::kGray: cv::cvtColor(index, bgr, cv::COLOR_GRAY2BGR); break;
  }
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

Rgb colorAt(const cv::Mat& table, double u) {
  const int i = static_cast<int>(std::lround(std::clamp(u, 0.0, 1.0) * 255.0));
  const cv::Vec3b& c = table.at<cv::Vec3b>(0, i);
  return Rgb{c[0], c[1], c[2]};
}

}  // namespace

void HeatmapOptions::validate() const {
  if (scale < 0 || scale > 64) {
    throw InvalidArgument("HeatmapOptions::scale " + std::to_string(scale) +
                          " is outside 0 (auto) .. 64");
  }
  if ((minValue && !std::isfinite(*minValue)) || (maxValue && !std::isfinite(*maxValue))) {
    throw InvalidArgument("HeatmapOptions: minValue / maxValue must be finite");
  }
  if (minValue && maxValue && !(*minValue < *maxValue)) {
    throw InvalidArgument("HeatmapOptions: minValue " + formatNumber(*minValue) +
                          " must be below maxValue " + formatNumber(*maxValue));
  }
}

RenderedHeatmap renderHeatmap(const Image<double>& values, const HeatmapOptions& options) {
  options.validate();
  if (values.empty()) throw InvalidArgument("renderHeatmap: the image is empty");
  const int w = values.width();
  const int h = values.height();

  RenderedHeatmap r;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double v = values(x, y);
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi) {  // nothing finite
    lo = 0.0;
    hi = 1.0;
  }
  lo = options.minValue.value_or(lo);
  hi = options.maxValue.value_or(hi);
  if (options.minValue && !options.maxValue && hi <= lo) hi = lo + 1.0;
  if (options.maxValue && !options.minValue && lo >= hi) lo = hi - 1.0;
  if (hi <= lo) {  // a flat field: centre it in the colour map
    lo -= 0.5;
    hi += 0.5;
  }
  r.minValue = lo;
  r.maxValue = hi;
  r.scale = options.scale > 0 ? options.scale : std::clamp(kAutoSide / std::max(w, h), 1, 64);

  // Cells, coloured, at one pixel per cell.
  const cv::Mat table = colormapTable(options.colormap);
  cv::Mat cells(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    auto* row = cells.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x) {
      const double v = values(x, y);
      Rgb c = kMissing;
      if (!std::isfinite(v)) {
        ++r.missing;
      } else {
        if (v < lo || v > hi) ++r.outOfRange;
        c = colorAt(table, (v - lo) / (hi - lo));
      }
      row[x] = cv::Vec3b(c.r, c.g, c.b);
    }
  }

  // Layout.
  const int titleH =
      options.title.empty() ? 0 : detail::textSize(options.title, detail::kLabelFont).height;
  const int top = options.title.empty() ? kMargin : kMargin + titleH + 12;
  r.cells = Rect{kMargin, top, w * r.scale, h * r.scale};
  const int barH = std::max(r.cells.height, 120);
  const Ticks ticks = niceTicks(lo, hi, std::clamp(barH / 40, 2, 8), false);
  int labelW = 0;
  for (const std::string& l : ticks.labels) {
    labelW = std::max(labelW, detail::textSize(l, detail::kTickFont).width);
  }
  const int captionH = detail::textSize("Ag", detail::kLabelFont).height;
  const int barX = r.cells.right() + 16;
  int width = r.cells.right() + kMargin;
  if (options.colorBar) {
    width =
        barX + kBarWidth + 6 + labelW + (options.valueLabel.empty() ? 0 : captionH + 12) + kMargin;
  }
  std::vector<std::string> notes;
  if (r.outOfRange > 0) {
    notes.push_back(std::to_string(r.outOfRange) + " cell(s) outside [" + formatNumber(lo) + ", " +
                    formatNumber(hi) + "] shown in the end colours");
  }
  if (r.missing > 0) notes.push_back(std::to_string(r.missing) + " cell(s) without a value (grey)");
  int notesH = 0;
  for (const std::string& n : notes) {
    const Size s = detail::textSize(n, detail::kNoteFont);
    notesH += s.height + 6;
    width = std::max(width, s.width + 2 * kMargin);
  }
  if (!options.title.empty()) {
    width =
        std::max(width, detail::textSize(options.title, detail::kLabelFont).width + 2 * kMargin);
  }
  const int contentH = options.colorBar ? std::max(r.cells.height, barH) : r.cells.height;
  const int height = top + contentH + kMargin + notesH;

  r.image = RgbImage(width, height, colors::kWhite);
  detail::Canvas canvas(detail::asMat(r.image));
  cv::Mat target = canvas.mat()(cv::Rect(r.cells.x, r.cells.y, r.cells.width, r.cells.height));
  cv::resize(cells, target, target.size(), 0, 0, cv::INTER_NEAREST);

  if (!options.title.empty()) {
    canvas.text(options.title, {width / 2.0, double(kMargin)}, detail::kLabelFont, detail::kTextColour,
                detail::HAlign::kCenter, detail::VAlign::kTop);
  }
  if (options.colorBar) {
    for (int y = 0; y < barH; ++y) {
      const double u = 1.0 - static_cast<double>(y) / (barH - 1);
      canvas.fillRect(Rect{barX, top + y, kBarWidth, 1}, colorAt(table, u));
    }
    canvas.rectOutline(Rect{barX - 1, top - 1, kBarWidth + 2, barH + 2}, Rgb{90, 90, 90});
    for (std::size_t i = 0; i < ticks.values.size(); ++i) {
      const double y = top + (1.0 - (ticks.values[i] - lo) / (hi - lo)) * (barH - 1);
      canvas.fillRect(Rect{barX + kBarWidth, static_cast<int>(std::lround(y)), 4, 1},
                      Rgb{90, 90, 90});
      canvas.text(ticks.labels[i], {barX + kBarWidth + 6.0, y}, detail::kTickFont, detail::kTextColour,
                  detail::HAlign::kLeft, detail::VAlign::kCenter);
    }
    if (!options.valueLabel.empty()) {
      canvas.verticalText(options.valueLabel,
                          {barX + kBarWidth + 6.0 + labelW + 8 + captionH / 2.0, top + barH / 2.0},
                          detail::kLabelFont, detail::kTextColour);
    }
  }
  for (const HeatmapMarker& m : options.markers) {
    const Point2d p = r.toPixel(m.at);
    const double half = std::clamp(1.5 * r.scale, 6.0, 14.0);
    for (int pass = 0; pass < 2; ++pass) {
      const Rgb c = pass == 0 ? colors::kBlack : m.color;
      const int t = pass == 0 ? 4 : 2;
      canvas.line({p.x - half, p.y}, {p.x + half, p.y}, c, t);
      canvas.line({p.x, p.y - half}, {p.x, p.y + half}, c, t);
    }
    if (!m.label.empty()) {
      const Point2d at{p.x + half + 3, p.y - half};
      canvas.text(m.label, {at.x + 1, at.y + 1}, detail::kNoteFont, colors::kBlack);
      canvas.text(m.label, at, detail::kNoteFont, m.color);
    }
  }
  double y = top + contentH + 8.0;
  for (const std::string& n : notes) {
    canvas.text(n, {double(kMargin), y}, detail::kNoteFont, Rgb{110, 110, 110});
    y += detail::textSize(n, detail::kNoteFont).height + 6;
  }
  return r;
}

RenderedHeatmap renderHeatmap(const Image<float>& values, const HeatmapOptions& options) {
  return renderHeatmap(toDouble(values), options);
}

RenderedHeatmap renderHeatmap(const Image<std::int32_t>& values, const HeatmapOptions& options) {
  return renderHeatmap(toDouble(values), options);
}

void saveHeatmap(const std::filesystem::path& path, const Image<double>& values,
                 const HeatmapOptions& options) {
  RenderedHeatmap r = renderHeatmap(values, options);
  detail::writePng(path, detail::asMat(r.image));
}

void saveHeatmap(const std::filesystem::path& path, const Image<float>& values,
                 const HeatmapOptions& options) {
  saveHeatmap(path, toDouble(values), options);
}

void saveHeatmap(const std::filesystem::path& path, const Image<std::int32_t>& values,
                 const HeatmapOptions& options) {
  saveHeatmap(path, toDouble(values), options);
}

}  // namespace vsr::report
