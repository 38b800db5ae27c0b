// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/plot.h"

#include <cmath>
#include <sstream>

#include "canvas.h"
#include "plot_renderer.h"
#include "png_mat.h"

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

void checkRange(const char* axis, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    std::ostringstream s;
    s << "Plot::" << axis << "range(" << lo << ", " << hi << "): need finite lo < hi";
    throw InvalidArgument(s.str());
  }
}

}  // namespace

void SeriesOptions::validate() const {
  if (lineWidth < 1 || lineWidth > 10) {
    throw InvalidArgument("SeriesOptions::lineWidth " + std::to_string(lineWidth) +
                          " is outside 1 .. 10");
  }
  if (markerSize < 1 || markerSize > 30) {
    throw InvalidArgument("SeriesOptions::markerSize " + std::to_string(markerSize) +
                          " is outside 1 .. 30");
  }
  if (!(bandAlpha > 0.0 && bandAlpha <= 1.0)) {
    throw InvalidArgument("SeriesOptions::bandAlpha " + std::to_string(bandAlpha) +
                          " is outside (0, 1]");
  }
}

Plot::Plot(std::string title) {
  settings_.title = std::move(title);
}

Plot& Plot::title(std::string text) {
  settings_.title = std::move(text);
  return *this;
}

Plot& Plot::xlabel(std::string text) {
  settings_.xlabel = std::move(text);
  return *this;
}

Plot& Plot::ylabel(std::string text) {
  settings_.ylabel = std::move(text);
  return *this;
}

Plot& Plot::xrange(double lo, double hi) {
  checkRange("x", lo, hi);
  settings_.xMin = lo;
  settings_.xMax = hi;
  return *this;
}

Plot& Plot::yrange(double lo, double hi) {
  checkRange("y", lo, hi);
  settings_.yMin = lo;
  settings_.yMax = hi;
  return *this;
}

Plot& Plot::grid(bool on) {
  settings_.grid = on;
  return *this;
}

Plot& Plot::logY(bool on) {
  settings_.logY = on;
  return *this;
}

Plot& Plot::legend(LegendPosition position) {
  settings_.legend = position;
  return *this;
}

Plot& Plot::line(std::string name, std::span<const double> x, std::span<const double> y,
                 const SeriesOptions& options) {
  return add(std::move(name), x, y, SeriesStyle::kLine, Uncertainty::kNone, {}, options);
}

Plot& Plot::points(std::string name, std::span<const double> x, std::span<const double> y,
                   const SeriesOptions& options) {
  return add(std::move(name), x, y, SeriesStyle::kPoints, Uncertainty::kNone, {}, options);
}

Plot& Plot::linePoints(std::string name, std::span<const double> x, std::span<const double> y,
                       const SeriesOptions& options) {
  return add(std::move(name), x, y, SeriesStyle::kLinePoints, Uncertainty::kNone, {}, options);
}

Plot& Plot::step(std::string name, std::span<const double> x, std::span<const double> y,
                 const SeriesOptions& options) {
  return add(std::move(name), x, y, SeriesStyle::kStep, Uncertainty::kNone, {}, options);
}

Plot& Plot::errorBars(std::string name, std::span<const double> x, std::span<const double> y,
                      std::span<const double> sigma, const SeriesOptions& options) {
  return add(std::move(name), x, y, SeriesStyle::kPoints, Uncertainty::kErrorBars, sigma, options);
}

Plot& Plot::band(std::string name, std::span<const double> x, std::span<const double> y,
                 std::span<const double> sigma, const SeriesOptions& options) {
  return add(std::move(name), x, y, SeriesStyle::kLine, Uncertainty::kBand, sigma, options);
}

Plot& Plot::add(std::string name, std::span<const double> x, std::span<const double> y,
                SeriesStyle style, Uncertainty uncertainty, std::span<const double> sigma,
                const SeriesOptions& options) {
  options.validate();
  if (x.size() != y.size()) {
    throw SizeError("Plot series '" + name + "': " + std::to_string(x.size()) + " x values but " +
                    std::to_string(y.size()) + " y values");
  }
  if (uncertainty != Uncertainty::kNone && sigma.size() != y.size()) {
    throw SizeError("Plot series '" + name + "': " + std::to_string(sigma.size()) +
                    " sigma values for " + std::to_string(y.size()) + " points");
  }
  if (uncertainty == Uncertainty::kNone && !sigma.empty()) {
    throw InvalidArgument("Plot series '" + name +
                          "': sigma given without error bars or a band (Uncertainty::kNone)");
  }
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    if (sigma[i] < 0.0) {
      std::ostringstream s;
      s << "Plot series '" << name << "': sigma[" << i << "] = " << sigma[i] << " is negative";
      throw InvalidArgument(s.str());
    }
  }
  const int index = static_cast<int>(series_.size());
  Series s;
  s.name = std::move(name);
  s.x.assign(x.begin(), x.end());
  s.y.assign(y.begin(), y.end());
  s.sigma.assign(sigma.begin(), sigma.end());
  s.style = style;
  s.uncertainty = uncertainty;
  s.color = options.color.value_or(seriesColor(index));
  s.marker = options.marker.value_or(seriesMarker(index));
  s.dash = options.dash.value_or(seriesDash(index));
  s.lineWidth = options.lineWidth;
  s.markerSize = options.markerSize;
  s.bandAlpha = options.bandAlpha;
  series_.push_back(std::move(s));
  return *this;
}

Plot& Plot::hline(double value, std::string label, std::optional<Rgb> color) {
  if (!std::isfinite(value)) throw InvalidArgument("Plot::hline: value must be finite");
  ReferenceLine l;
  l.horizontal = true;
  l.value = value;
  l.label = std::move(label);
  if (color) l.color = *color;
  lines_.push_back(std::move(l));
  return *this;
}

Plot& Plot::vline(double value, std::string label, std::optional<Rgb> color) {
  if (!std::isfinite(value)) throw InvalidArgument("Plot::vline: value must be finite");
  ReferenceLine l;
  l.horizontal = false;
  l.value = value;
  l.label = std::move(label);
  if (color) l.color = *color;
  lines_.push_back(std::move(l));
  return *this;
}

bool Plot::hasData() const {
  for (const Series& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!settings_.logY || s.y[i] > 0.0)) {
        return true;
      }
    }
  }
  return false;
}

void Plot::validateSize(Size size) {
  if (size.width < kMinSize.width || size.height < kMinSize.height || size.width > kMaxSize.width ||
      size.height > kMaxSize.height) {
    throw InvalidArgument("plot size " + toString(size) + " is outside " + toString(kMinSize) +
                          " .. " + toString(kMaxSize));
  }
}

PlotLayout Plot::layout(Size size) const {
  return detail::computeLayout(*this, size);
}

PlotTransform Plot::transform(Size size) const {
  return layout(size).transform;
}

RgbImage Plot::renderImage(Size size) const {
  const PlotLayout l = layout(size);
  RgbImage image(size.width, size.height);
  detail::Canvas canvas(detail::asMat(image));
  detail::renderPlot(*this, l, canvas);
  return image;
}

void Plot::save(const std::filesystem::path& path, Size size) const {
  RgbImage image = renderImage(size);
  detail::writePng(path, detail::asMat(image));
}

}  // namespace vsr::report
