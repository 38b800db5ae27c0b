// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// 2-D line and scatter plots written as PNG, drawn with OpenCV only (no GUI, no Python).
///
/// \code
///   vsr::report::Plot p("Range vs truth");
///   p.xlabel("true range [m]").ylabel("estimated [m]");
///   p.line("estimate", x, y).points("targets", x2, y2);
///   p.band("model +- 1 sigma", x, model, sigma);
///   p.hline(2.0, "stop distance");
///   p.save("out/range.png");                         // 900x560 by default
///   vsr::report::RgbImage img = p.renderImage({600, 400});   // for composition
/// \endcode
///
/// Non-finite values (NaN, inf) in a series are gaps: the line breaks there and the point is not
/// drawn. Data outside fixed ranges, and non-positive values on a log axis, are not drawn and a
/// note on the plot says how many points were left out. A plot without any data still draws its
/// axes, with a "no data" note.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/report/palette.h"
#include "vsrover/report/plot_transform.h"
#include "vsrover/report/rgb_image.h"
#include "vsrover/report/ticks.h"

namespace vsr::report {

/// Size of a saved plot unless told otherwise.
inline constexpr Size kDefaultPlotSize{900, 560};

/// How the points of a series are joined.
enum class SeriesStyle {
  kLine,        ///< Straight segments between consecutive points.
  kPoints,      ///< A marker at each point.
  kLinePoints,  ///< Both.
  kStep,  ///< Horizontal to the next x, then vertical (a "post" step, for piecewise constants).
};

/// Per-point uncertainty drawn with a series.
enum class Uncertainty {
  kNone,
  kErrorBars,  ///< A vertical bar from y - sigma to y + sigma with caps at each point.
  kBand,       ///< A translucent band between y - sigma and y + sigma.
};

/// Where the legend goes (inside the axis box).
enum class LegendPosition {
  kAuto,  ///< The corner covering the least data (ties: top right, top left, bottom right, ...).
  kTopRight,
  kTopLeft,
  kBottomRight,
  kBottomLeft,
  kNone,  ///< No legend.
};

/// Appearance of one series; unset fields take the series' default (palette.h).
struct SeriesOptions {
  std::optional<Rgb> color;      ///< Default: seriesColor(series index).
  std::optional<Marker> marker;  ///< Default: seriesMarker(series index).
  std::optional<Dash> dash;      ///< Default: seriesDash(series index).
  int lineWidth = 2;             ///< Line thickness in pixels, 1 .. 10.
  int markerSize = 4;            ///< Marker radius in pixels, 1 .. 30.
  double bandAlpha = 0.25;       ///< Opacity of a band, (0, 1].

  /// \throws vsr::InvalidArgument naming the field and its range.
  void validate() const;
};

/// One data series as stored by a Plot (defaults already resolved).
struct Series {
  std::string name;           ///< Legend text; empty: not in the legend.
  std::vector<double> x;      ///< Abscissae.
  std::vector<double> y;      ///< Ordinates, one per x.
  std::vector<double> sigma;  ///< Empty, or one uncertainty per point (>= 0; NaN: none there).
  SeriesStyle style = SeriesStyle::kLine;
  Uncertainty uncertainty = Uncertainty::kNone;
  Rgb color;
  Marker marker = Marker::kCircle;
  Dash dash = Dash::kSolid;
  int lineWidth = 2;
  int markerSize = 4;
  double bandAlpha = 0.25;
};

/// A horizontal (y = value) or vertical (x = value) line across the axis box, with a label.
struct ReferenceLine {
  bool horizontal = true;
  double value = 0.0;
  std::string label;
  Rgb color{90, 90, 90};
  Dash dash = Dash::kDashed;
};

/// Everything about a plot except its data.
struct PlotSettings {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::optional<double> xMin, xMax;  ///< Fixed x range (both set by Plot::xrange()).
  std::optional<double> yMin, yMax;  ///< Fixed y range (both set by Plot::yrange()).
  bool grid = true;
  bool logY = false;
  LegendPosition legend = LegendPosition::kAuto;
};

/// Where things go on a plot of a given size: the data <-> pixel map and the ticks.
struct PlotLayout {
  Size size;                ///< Image size.
  PlotTransform transform;  ///< Data <-> pixels; transform.area() is the axis box.
  Ticks xTicks;             ///< Ticks of the x axis (range = transform x range).
  Ticks yTicks;             ///< Ticks of the y axis (range = transform y range).
};

/// A 2-D plot: series, reference lines, labels. Setters return *this for chaining. Copyable.
class Plot {
 public:
  static constexpr Size kMinSize{160, 120};      ///< Smallest image a plot renders into.
  static constexpr Size kMaxSize{16384, 16384};  ///< Largest.

  explicit Plot(std::string title = {});

  Plot& title(std::string text);
  Plot& xlabel(std::string text);
  Plot& ylabel(std::string text);
  /// Fixed x range (lo < hi, finite); ticks are the nice numbers inside it.
  /// \throws vsr::InvalidArgument otherwise.
  Plot& xrange(double lo, double hi);
  /// Fixed y range (lo < hi, finite; on a log axis lo must be > 0 when the plot is drawn).
  Plot& yrange(double lo, double hi);
  /// Grid lines at the ticks (default on).
  Plot& grid(bool on = true);
  /// Logarithmic y axis (default off). Values <= 0 are left out (and counted in a note).
  Plot& logY(bool on = true);
  Plot& legend(LegendPosition position);

  /// Adds a series drawn as a line (x and y of equal length; vsr::SizeError otherwise).
  Plot& line(std::string name, std::span<const double> x, std::span<const double> y,
             const SeriesOptions& options = {});
  /// Adds a series drawn as markers.
  Plot& points(std::string name, std::span<const double> x, std::span<const double> y,
               const SeriesOptions& options = {});
  /// Adds a series drawn as a line with markers.
  Plot& linePoints(std::string name, std::span<const double> x, std::span<const double> y,
                   const SeriesOptions& options = {});
  /// Adds a series drawn as steps (value y[i] holds from x[i] to x[i+1]).
  Plot& step(std::string name, std::span<const double> x, std::span<const double> y,
             const SeriesOptions& options = {});
  /// Adds markers with error bars y +- sigma (sigma >= 0 or NaN, one per point).
  Plot& errorBars(std::string name, std::span<const double> x, std::span<const double> y,
                  std::span<const double> sigma, const SeriesOptions& options = {});
  /// Adds a line with a shaded band y +- sigma.
  Plot& band(std::string name, std::span<const double> x, std::span<const double> y,
             std::span<const double> sigma, const SeriesOptions& options = {});
  /// General form of the above. \p sigma may be empty when \p uncertainty is kNone.
  /// \throws vsr::SizeError when lengths differ; vsr::InvalidArgument for a negative sigma or
  /// invalid options.
  Plot& add(std::string name, std::span<const double> x, std::span<const double> y,
            SeriesStyle style, Uncertainty uncertainty = Uncertainty::kNone,
            std::span<const double> sigma = {}, const SeriesOptions& options = {});

  /// A horizontal reference line at y = \p value (finite), e.g. hline(2.0, "stop distance").
  /// Reference lines are included in the automatic range.
  Plot& hline(double value, std::string label = {}, std::optional<Rgb> color = {});
  /// A vertical reference line at x = \p value.
  Plot& vline(double value, std::string label = {}, std::optional<Rgb> color = {});

  [[nodiscard]] const PlotSettings& settings() const { return settings_; }
  [[nodiscard]] const std::vector<Series>& series() const { return series_; }
  [[nodiscard]] const std::vector<ReferenceLine>& referenceLines() const { return lines_; }
  /// Whether any series has at least one drawable point.
  [[nodiscard]] bool hasData() const;

  /// Axis box, ranges and ticks of this plot rendered at \p size.
  /// \throws vsr::InvalidArgument for a size outside [kMinSize, kMaxSize] (or too small for the
  /// labels), or a log axis with a non-positive fixed range.
  [[nodiscard]] PlotLayout layout(Size size = kDefaultPlotSize) const;
  /// layout(size).transform: where data lands in renderImage(size).
  [[nodiscard]] PlotTransform transform(Size size = kDefaultPlotSize) const;
  /// Renders the plot (throws like layout()).
  [[nodiscard]] RgbImage renderImage(Size size = kDefaultPlotSize) const;
  /// Renders and writes a PNG (vsr::IoError naming the path when it cannot be written).
  void save(const std::filesystem::path& path, Size size = kDefaultPlotSize) const;

  /// \throws vsr::InvalidArgument naming \p size unless it lies in [kMinSize, kMaxSize].
  static void validateSize(Size size);

 private:
  PlotSettings settings_;
  std::vector<Series> series_;
  std::vector<ReferenceLine> lines_;
};

}  // namespace vsr::report
