// SPDX-License-Identifier: GPL-2.0-or-later
#include "plot_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "vsrover/core/error.h"

namespace vsr::report::detail {
namespace {

constexpr Rgb kAxis{70, 70, 70};
constexpr Rgb kGrid{228, 228, 228};
constexpr Rgb kNote{110, 110, 110};
constexpr int kTickLength = 5;
constexpr double kFarBelow = 1e7;  // local row standing in for "log of a value <= 0"

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool empty() const { return lo > hi; }
};

bool drawable(double x, double y, bool logY) {
  return std::isfinite(x) && std::isfinite(y) && (!logY || y > 0.0);
}

Ticks axisTicks(std::optional<double> fixedLo, std::optional<double> fixedHi, const Extent& data,
                bool logAxis, int target) {
  if (fixedLo && fixedHi) {
    if (logAxis) {
      if (*fixedLo <= 0.0) {
        std::ostringstream s;
        s << "Plot: a log y axis needs a positive range, got yrange(" << *fixedLo << ", "
          << *fixedHi << ")";
        throw InvalidArgument(s.str());
      }
      return logTicks(*fixedLo, *fixedHi, false);
    }
    return niceTicks(*fixedLo, *fixedHi, target, false);
  }
  if (data.empty()) return logAxis ? logTicks(1.0, 10.0, true) : niceTicks(0.0, 1.0, target, true);
  return logAxis ? logTicks(data.lo, data.hi, true) : niceTicks(data.lo, data.hi, target, true);
}

int maxLabelWidth(const Ticks& t, Font f) {
  int w = 0;
  for (const std::string& l : t.labels) w = std::max(w, textSize(l, f).width);
  return w;
}

// Drawable runs of a series: index ranges [begin, end) of consecutive drawable points.
std::vector<std::pair<std::size_t, std::size_t>> runs(const Series& s, bool logY) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i < s.x.size()) {
    while (i < s.x.size() && !drawable(s.x[i], s.y[i], logY)) ++i;
    const std::size_t begin = i;
    while (i < s.x.size() && drawable(s.x[i], s.y[i], logY)) ++i;
    if (i > begin) out.emplace_back(begin, i);
  }
  return out;
}

class Renderer {
 public:
  Renderer(const Plot& plot, const PlotLayout& layout, Canvas& canvas)
      : plot_(plot),
        settings_(plot.settings()),
        layout_(layout),
        t_(layout.transform),
        area_(layout.transform.area()),
        canvas_(canvas),
        inner_(canvas.mat()(cv::Rect(area_.x, area_.y, area_.width, area_.height))) {}

  void draw() {
    canvas_.fill(colors::kWhite);
    if (settings_.grid) drawGrid();
    for (const ReferenceLine& l : plot_.referenceLines()) drawReferenceLine(l);
    for (const Series& s : plot_.series()) {
      if (s.uncertainty == Uncertainty::kBand) drawBand(s);
    }
    for (const Series& s : plot_.series()) drawSeries(s);
    for (const ReferenceLine& l : plot_.referenceLines()) drawReferenceLabel(l);
    drawAxes();
    drawNotes();
    drawLegend();
  }

 private:
  // Local (axis-box) pixel of a data point.
  [[nodiscard]] Point2d local(double x, double y) const {
    const double r = t_.row(y);
    return Point2d{t_.column(x) - area_.x,
                   (std::isfinite(r) ? r : area_.bottom() + kFarBelow) - area_.y};
  }

  void drawGrid() {
    for (double v : layout_.xTicks.values) {
      const int c = static_cast<int>(std::lround(t_.column(v)));
      canvas_.fillRect(Rect{c, area_.y, 1, area_.height}, kGrid);
    }
    for (double v : layout_.yTicks.values) {
      const int r = static_cast<int>(std::lround(t_.row(v)));
      canvas_.fillRect(Rect{area_.x, r, area_.width, 1}, kGrid);
    }
  }

  void drawReferenceLine(const ReferenceLine& l) {
    const double w = area_.width - 1;
    const double h = area_.height - 1;
    if (l.horizontal) {
      const double r = local(t_.xMin(), l.value).y;
      inner_.polyline({{0, r}, {w, r}}, l.color, 1, l.dash);
    } else {
      const double c = local(l.value, t_.yMax()).x;
      inner_.polyline({{c, 0}, {c, h}}, l.color, 1, l.dash);
    }
  }

  void drawReferenceLabel(const ReferenceLine& l) {
    if (l.label.empty()) return;
    if (l.horizontal) {
      const double r = local(t_.xMin(), l.value).y;
      if (r < 0 || r > area_.height - 1) return;
      // Above the line, unless that would leave the box.
      const bool above = r > textSize(l.label, kNoteFont).height + 4;
      inner_.text(l.label, {area_.width - 6.0, above ? r - 3 : r + 3}, kNoteFont, l.color,
                  HAlign::kRight, above ? VAlign::kBottom : VAlign::kTop);
    } else {
      const double c = local(l.value, t_.yMax()).x;
      if (c < 0 || c > area_.width - 1) return;
      const bool right = c + textSize(l.label, kNoteFont).width + 8 < area_.width;
      inner_.text(l.label, {right ? c + 4 : c - 4, 4.0}, kNoteFont, l.color,
                  right ? HAlign::kLeft : HAlign::kRight, VAlign::kTop);
    }
  }

  void drawBand(const Series& s) {
    std::size_t i = 0;
    const std::size_t n = s.x.size();
    auto ok = [&](std::size_t k) {
      return drawable(s.x[k], s.y[k], settings_.logY) && std::isfinite(s.sigma[k]);
    };
    while (i < n) {
      while (i < n && !ok(i)) ++i;
      std::vector<Point2d> upper;
      std::vector<Point2d> lower;
      while (i < n && ok(i)) {
        upper.push_back(local(s.x[i], s.y[i] + s.sigma[i]));
        lower.push_back(local(s.x[i], s.y[i] - s.sigma[i]));
        ++i;
      }
      if (upper.size() < 2) continue;
      upper.insert(upper.end(), lower.rbegin(), lower.rend());
      inner_.fillPolygon(upper, s.color, s.bandAlpha);
    }
  }

  void drawSeries(const Series& s) {
    const bool logY = settings_.logY;
    const bool lines = s.style == SeriesStyle::kLine || s.style == SeriesStyle::kLinePoints ||
                       s.style == SeriesStyle::kStep;
    const bool markers = s.style == SeriesStyle::kPoints || s.style == SeriesStyle::kLinePoints;
    if (lines) {
      for (const auto& [b, e] : runs(s, logY)) {
        std::vector<Point2d> path;
        for (std::size_t i = b; i < e; ++i) {
          if (s.style == SeriesStyle::kStep && i > b) path.push_back(local(s.x[i], s.y[i - 1]));
          path.push_back(local(s.x[i], s.y[i]));
        }
        if (path.size() == 1) {
          inner_.circle(path[0], s.lineWidth, s.color, -1);  // a lone point still shows
        } else {
          inner_.polyline(path, s.color, s.lineWidth, s.dash);
        }
      }
    }
    if (s.uncertainty == Uncertainty::kErrorBars) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!drawable(s.x[i], s.y[i], logY) || !std::isfinite(s.sigma[i])) continue;
        const Point2d top = local(s.x[i], s.y[i] + s.sigma[i]);
        const Point2d bottom = local(s.x[i], s.y[i] - s.sigma[i]);
        const double cap = s.markerSize + 1.0;
        inner_.line(top, bottom, s.color, 1);
        inner_.line({top.x - cap, top.y}, {top.x + cap, top.y}, s.color, 1);
        if (bottom.y < area_.height + kFarBelow / 2) {
          inner_.line({bottom.x - cap, bottom.y}, {bottom.x + cap, bottom.y}, s.color, 1);
        }
      }
    }
    if (markers) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (drawable(s.x[i], s.y[i], logY)) {
          inner_.marker(local(s.x[i], s.y[i]), s.marker, s.markerSize, s.color);
        }
      }
    }
  }

  void drawAxes() {
    canvas_.rectOutline(Rect{area_.x - 1, area_.y - 1, area_.width + 2, area_.height + 2}, kAxis);
    const int tickH = textSize("0", kTickFont).height;
    for (std::size_t i = 0; i < layout_.xTicks.values.size(); ++i) {
      const int c = static_cast<int>(std::lround(t_.column(layout_.xTicks.values[i])));
      canvas_.fillRect(Rect{c, area_.bottom() + 1, 1, kTickLength}, kAxis);
      canvas_.text(layout_.xTicks.labels[i], {double(c), area_.bottom() + kTickLength + 4.0},
                   kTickFont, detail::kTextColour, HAlign::kCenter, VAlign::kTop);
    }
    for (std::size_t i = 0; i < layout_.yTicks.values.size(); ++i) {
      const int r = static_cast<int>(std::lround(t_.row(layout_.yTicks.values[i])));
      canvas_.fillRect(Rect{area_.x - 1 - kTickLength, r, kTickLength, 1}, kAxis);
      canvas_.text(layout_.yTicks.labels[i], {area_.x - kTickLength - 5.0, double(r)}, kTickFont,
                   detail::kTextColour, HAlign::kRight, VAlign::kCenter);
    }
    if (!settings_.xlabel.empty()) {
      canvas_.text(settings_.xlabel,
                   {area_.x + area_.width / 2.0, area_.bottom() + kTickLength + tickH + 12.0},
                   kLabelFont, detail::kTextColour, HAlign::kCenter, VAlign::kTop);
    }
    if (!settings_.ylabel.empty()) {
      const int labelW = maxLabelWidth(layout_.yTicks, kTickFont);
      const int h = textSize(settings_.ylabel, kLabelFont).height;
      canvas_.verticalText(
          settings_.ylabel,
          {area_.x - kTickLength - labelW - 12.0 - h / 2.0, area_.y + area_.height / 2.0},
          kLabelFont, detail::kTextColour);
    }
    if (!settings_.title.empty()) {
      canvas_.text(settings_.title, {layout_.size.width / 2.0, 10.0}, kTitleFont, detail::kTextColour,
                   HAlign::kCenter, VAlign::kTop);
    }
  }

  void drawNotes() {
    if (!plot_.hasData()) {
      inner_.text("no data", {area_.width / 2.0, area_.height / 2.0}, kLabelFont, kNote,
                  HAlign::kCenter, VAlign::kCenter);
    }
    long outside = 0;
    long nonPositive = 0;
    for (const Series& s : plot_.series()) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;  // a gap, on purpose
        if (settings_.logY && s.y[i] <= 0.0) {
          ++nonPositive;
        } else if (!t_.inside(s.x[i], s.y[i])) {
          ++outside;
        }
      }
    }
    std::vector<std::string> notes;
    if (outside > 0)
      notes.push_back(std::to_string(outside) + " point(s) outside the axes not shown");
    if (nonPositive > 0) {
      notes.push_back(std::to_string(nonPositive) + " value(s) <= 0 not shown (log y)");
    }
    double y = area_.height - 6.0;
    for (const std::string& n : notes) {
      inner_.text(n, {6.0, y}, kNoteFont, kNote, HAlign::kLeft, VAlign::kBottom);
      y -= textSize(n, kNoteFont).height + 4;
    }
  }

  struct LegendBox {
    Rect rect;
    int rowHeight = 0;
  };

  [[nodiscard]] LegendBox legendBox(LegendPosition pos, int width, int height,
                                    int rowHeight) const {
    constexpr int kMargin = 8;
    const bool right = pos == LegendPosition::kTopRight || pos == LegendPosition::kBottomRight;
    const bool top = pos == LegendPosition::kTopRight || pos == LegendPosition::kTopLeft;
    return LegendBox{Rect{right ? area_.width - width - kMargin : kMargin,
                          top ? kMargin : area_.height - height - kMargin, width, height},
                     rowHeight};
  }

  // Number of data samples (vertices and points along segments) a local rectangle covers.
  [[nodiscard]] long covered(const Rect& r) const {
    long count = 0;
    auto hit = [&](Point2d p) {
      if (p.x >= r.x && p.x < r.right() && p.y >= r.y && p.y < r.bottom()) ++count;
    };
    for (const Series& s : plot_.series()) {
      for (const auto& [b, e] : runs(s, settings_.logY)) {
        Point2d prev = local(s.x[b], s.y[b]);
        hit(prev);
        for (std::size_t i = b + 1; i < e; ++i) {
          const Point2d cur = local(s.x[i], s.y[i]);
          const bool joined = s.style != SeriesStyle::kPoints;
          const int steps = joined ? 16 : 1;
          for (int k = 1; k <= steps; ++k) {
            const double u = static_cast<double>(k) / steps;
            hit(Point2d{prev.x + u * (cur.x - prev.x), prev.y + u * (cur.y - prev.y)});
          }
          prev = cur;
        }
      }
    }
    return count;
  }

  void drawLegend() {
    if (settings_.legend == LegendPosition::kNone) return;
    std::vector<const Series*> entries;
    for (const Series& s : plot_.series()) {
      if (!s.name.empty()) entries.push_back(&s);
    }
    if (entries.empty()) return;
    constexpr int kSample = 30;
    int textW = 0;
    int rowH = 0;
    for (const Series* s : entries) {
      const Size ts = textSize(s->name, kNoteFont);
      textW = std::max(textW, ts.width);
      rowH = std::max({rowH, ts.height + 6, 2 * s->markerSize + 6});
    }
    const int width = 10 + kSample + 8 + textW + 10;
    const int height = 6 + rowH * static_cast<int>(entries.size()) + 4;
    LegendPosition pos = settings_.legend;
    if (pos == LegendPosition::kAuto) {
      long best = std::numeric_limits<long>::max();
      for (LegendPosition p : {LegendPosition::kTopRight, LegendPosition::kTopLeft,
                               LegendPosition::kBottomRight, LegendPosition::kBottomLeft}) {
        const long c = covered(legendBox(p, width, height, rowH).rect);
        if (c < best) {
          best = c;
          pos = p;
        }
      }
    }
    const LegendBox box = legendBox(pos, width, height, rowH);
    inner_.fillRect(box.rect, colors::kWhite, 0.88);
    inner_.rectOutline(box.rect, Rgb{180, 180, 180});
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Series& s = *entries[i];
      const double cy = box.rect.y + 6 + rowH * (static_cast<double>(i) + 0.5);
      const double x0 = box.rect.x + 10.0;
      const double x1 = x0 + kSample;
      if (s.uncertainty == Uncertainty::kBand) {
        inner_.fillRect(
            Rect{static_cast<int>(x0), static_cast<int>(cy) - rowH / 3, kSample, 2 * (rowH / 3)},
            s.color, s.bandAlpha);
      }
      if (s.style != SeriesStyle::kPoints) {
        inner_.polyline({{x0, cy}, {x1, cy}}, s.color, s.lineWidth, s.dash);
      }
      if (s.uncertainty == Uncertainty::kErrorBars) {
        inner_.line({(x0 + x1) / 2, cy - rowH / 2.0 + 2}, {(x0 + x1) / 2, cy + rowH / 2.0 - 2},
                    s.color, 1);
      }
      if (s.style == SeriesStyle::kPoints || s.style == SeriesStyle::kLinePoints) {
        inner_.marker({(x0 + x1) / 2, cy}, s.marker, s.markerSize, s.color);
      }
      inner_.text(s.name, {x1 + 8, cy}, kNoteFont, detail::kTextColour, HAlign::kLeft, VAlign::kCenter);
    }
  }

  const Plot& plot_;
  const PlotSettings& settings_;
  const PlotLayout& layout_;
  const PlotTransform& t_;
  Rect area_;
  Canvas& canvas_;
  Canvas inner_;
};

}  // namespace

PlotLayout computeLayout(const Plot& plot, Size size) {
  Plot::validateSize(size);
  const PlotSettings& st = plot.settings();
  const bool logY = st.logY;
  const bool fixedX = st.xMin.has_value() && st.xMax.has_value();

  Extent xs;
  Extent ys;
  for (const Series& s : plot.series()) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!drawable(s.x[i], s.y[i], logY)) continue;
      xs.add(s.x[i]);
      if (fixedX && (s.x[i] < *st.xMin || s.x[i] > *st.xMax)) continue;  // fit y to what shows
      ys.add(s.y[i]);
      if (s.uncertainty != Uncertainty::kNone && std::isfinite(s.sigma[i])) {
        ys.add(s.y[i] + s.sigma[i]);
        if (!logY || s.y[i] - s.sigma[i] > 0.0) ys.add(s.y[i] - s.sigma[i]);
      }
    }
  }
  for (const ReferenceLine& l : plot.referenceLines()) {
    if (!l.horizontal) {
      xs.add(l.value);
    } else if (!logY || l.value > 0.0) {
      ys.add(l.value);
    }
  }

  const int tickH = textSize("0", kTickFont).height;
  const int labelH = textSize("Ag", kLabelFont).height;
  const int top = st.title.empty() ? 14 : textSize(st.title, kTitleFont).height + 22;
  const int bottom = kTickLength + 4 + tickH + (st.xlabel.empty() ? 0 : labelH + 12) + 10;
  const int areaH = size.height - top - bottom;
  if (areaH < 30) {
    throw InvalidArgument("plot size " + toString(size) + " leaves no room for the axes (" +
                          std::to_string(areaH) + " rows)");
  }
  const Ticks yTicks = axisTicks(st.yMin, st.yMax, ys, logY, std::clamp(areaH / 55, 2, 10));
  const int left = kTickLength + 5 + maxLabelWidth(yTicks, kTickFont) + 8 +
                   (st.ylabel.empty() ? 0 : labelH + 10) + 4;
  int right = 24;
  Ticks xTicks;
  for (int pass = 0; pass < 2; ++pass) {
    const int areaW = size.width - left - right;
    if (areaW < 40) {
      throw InvalidArgument("plot size " + toString(size) + " leaves no room for the axes (" +
                            std::to_string(areaW) + " columns)");
    }
    xTicks =
        axisTicks(st.xMin, st.xMax, xs, false,
                  std::clamp(areaW / std::max(90, 2 * maxLabelWidth(xTicks, kTickFont)), 2, 10));
    const int need =
        xTicks.labels.empty() ? 0 : textSize(xTicks.labels.back(), kTickFont).width / 2 + 6;
    if (need <= right) break;
    right = need;
  }
  const Rect area{left, top, size.width - left - right, areaH};
  return PlotLayout{size, PlotTransform(area, xTicks.lo, xTicks.hi, yTicks.lo, yTicks.hi, logY),
                    xTicks, yTicks};
}

void renderPlot(const Plot& plot, const PlotLayout& layout, Canvas& canvas) {
  Renderer(plot, layout, canvas).draw();
}

}  // namespace vsr::report::detail
