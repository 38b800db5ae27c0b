// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/plot.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"
#include "vsrover/core/numbers.h"

namespace vsr::report {
namespace {

using testing::dark;
using testing::light;
using testing::near;
using testing::pixelAt;

std::vector<double> range(double from, double to, int n) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v.push_back(from + (to - from) * i / (n - 1));
  return v;
}

SeriesOptions black() {
  SeriesOptions o;
  o.color = colors::kBlack;
  return o;
}

TEST(Plot, KnownLineLandsWhereTheTransformSays) {
  const std::vector<double> x = range(0.0, 10.0, 11);
  std::vector<double> y;
  y.reserve(x.size());
  for (double v : x) y.push_back(2.0 * v + 1.0);
  Plot p("line");
  p.xlabel("x").ylabel("y").line("2x+1", x, y, black()).legend(LegendPosition::kNone);
  const Size size{800, 500};
  const RgbImage img = p.renderImage(size);
  ASSERT_EQ(img.size(), size);
  const PlotTransform t = p.transform(size);
  EXPECT_LE(t.xMin(), 0.0);
  EXPECT_GE(t.xMax(), 10.0);
  EXPECT_LE(t.yMin(), 1.0);
  EXPECT_GE(t.yMax(), 21.0);
  for (int i = 0; i < 20; ++i) {
    const double xv = 0.25 + 0.5 * i;
    const Point2d on = t.toPixel(xv, 2.0 * xv + 1.0);
    EXPECT_TRUE(dark(pixelAt(img, on))) << "x = " << xv;
    // 12 pixels above and below the line there is background (white or grid grey).
    EXPECT_TRUE(light(pixelAt(img, {on.x, on.y - 12}))) << "x = " << xv;
    EXPECT_TRUE(light(pixelAt(img, {on.x, on.y + 12}))) << "x = " << xv;
  }
  // Round trip of the transform.
  const Point2d px = t.toPixel(3.7, 8.2);
  const Point2d back = t.toData(px);
  EXPECT_NEAR(back.x, 3.7, 1e-9);
  EXPECT_NEAR(back.y, 8.2, 1e-9);
  // The axis box is inside the image with room for labels on the left and below.
  EXPECT_GT(t.area().x, 30);
  EXPECT_LT(t.area().bottom(), size.height - 30);
}

TEST(Plot, LayoutTicksAreNiceAndSpanTheAxes) {
  Plot p;
  p.points("p", std::vector<double>{-3.2, 47.9}, std::vector<double>{0.013, 0.088});
  const PlotLayout l = p.layout();
  EXPECT_EQ(l.size, kDefaultPlotSize);
  EXPECT_DOUBLE_EQ(l.xTicks.lo, l.transform.xMin());
  EXPECT_DOUBLE_EQ(l.xTicks.hi, l.transform.xMax());
  EXPECT_DOUBLE_EQ(l.yTicks.values.front(), l.transform.yMin());
  EXPECT_DOUBLE_EQ(l.yTicks.values.back(), l.transform.yMax());
  EXPECT_LE(l.transform.xMin(), -3.2);
  EXPECT_GE(l.transform.xMax(), 47.9);
  for (double v : l.xTicks.values) {
    EXPECT_NEAR(v / l.xTicks.step, std::round(v / l.xTicks.step), 1e-6) << v;
  }
  EXPECT_GE(l.xTicks.values.size(), 3U);
  EXPECT_GE(l.yTicks.values.size(), 3U);
}

TEST(Plot, NaNValuesAreGaps) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
  const std::vector<double> y = {0, 1, 2, kNaN, 4, 5, 6};
  Plot p;
  p.line("gappy", x, y, black()).legend(LegendPosition::kNone).grid(false);
  const RgbImage img = p.renderImage();
  const PlotTransform t = p.transform();
  EXPECT_TRUE(dark(pixelAt(img, t.toPixel(1.5, 1.5))));
  EXPECT_TRUE(dark(pixelAt(img, t.toPixel(4.5, 4.5))));
  // Between 2 and 4 there is no line (it would pass through (3, 3)).
  EXPECT_FALSE(near(img, t.toPixel(3.0, 3.0), 3, [](Rgb c) { return !light(c); }));
}

TEST(Plot, EmptyAndAllNaNSeriesStillRenderAxesWithANote) {
  for (const std::vector<double>& y : {std::vector<double>{}, std::vector<double>{kNaN, kNaN}}) {
    std::vector<double> x(y.size(), 1.0);
    Plot p("nothing");
    p.line("empty", x, y);
    EXPECT_FALSE(p.hasData());
    const RgbImage img = p.renderImage();
    const Rect area = p.transform().area();
    // "no data" is written in the middle of the axis box.
    EXPECT_TRUE(near(img, {area.x + area.width / 2.0, area.y + area.height / 2.0}, 12,
                     [](Rgb c) { return !light(c, 180); }));
    // The axis frame is drawn.
    EXPECT_TRUE(dark(img(area.x - 1, area.y + area.height / 2), 120));
    EXPECT_TRUE(dark(img(area.x + area.width / 2, area.bottom()), 120));
  }
  Plot none;
  EXPECT_NO_THROW((void)none.renderImage({200, 150}));
}

TEST(Plot, PointsUseDistinctDefaultColoursAndMarkers) {
  Plot p;
  for (int i = 0; i < 3; ++i) {
    p.points("s" + std::to_string(i), std::vector<double>{double(i)},
             std::vector<double>{double(i)});
  }
  ASSERT_EQ(p.series().size(), 3U);
  EXPECT_NE(p.series()[0].color, p.series()[1].color);
  EXPECT_NE(p.series()[1].color, p.series()[2].color);
  EXPECT_NE(p.series()[0].marker, p.series()[1].marker);
  const RgbImage img = p.legend(LegendPosition::kNone).renderImage();
  const PlotTransform t = p.transform();
  for (int i = 0; i < 3; ++i) {
    const Rgb c = p.series()[static_cast<std::size_t>(i)].color;
    EXPECT_LE(testing::distance(pixelAt(img, t.toPixel(i, i)), c), 30) << "series " << i;
  }
  // The first seven colours are all different.
  for (int a = 0; a < kPaletteSize; ++a) {
    for (int b = a + 1; b < kPaletteSize; ++b) EXPECT_NE(seriesColor(a), seriesColor(b));
  }
  EXPECT_NE(seriesDash(0), seriesDash(kPaletteSize));  // a repeated colour gets another dash
}

TEST(Plot, ReferenceLinesAreDrawnAndIncludedInTheRange) {
  Plot p;
  p.line("range", std::vector<double>{0, 10}, std::vector<double>{3, 10}).hline(2.0, "stop");
  p.vline(-1.0, "start");
  const PlotTransform t = p.transform();
  EXPECT_LE(t.yMin(), 2.0);
  EXPECT_LE(t.xMin(), -1.0);
  const RgbImage img = p.renderImage();
  const int row = static_cast<int>(std::lround(t.row(2.0)));
  int inked = 0;
  for (int x = t.area().x; x < t.area().right(); ++x) inked += dark(img(x, row), 170) ? 1 : 0;
  // Dashed: a good part of the width, but not all of it.
  EXPECT_GT(inked, t.area().width / 3);
  EXPECT_LT(inked, t.area().width * 9 / 10);
  const int col = static_cast<int>(std::lround(t.column(-1.0)));
  int vinked = 0;
  for (int y = t.area().y; y < t.area().bottom(); ++y) vinked += dark(img(col, y), 170) ? 1 : 0;
  EXPECT_GT(vinked, t.area().height / 3);
}

TEST(Plot, StepsGoAcrossThenUp) {
  Plot p;
  p.step("s", std::vector<double>{0, 1, 2}, std::vector<double>{0, 1, 1}, black()).grid(false);
  p.legend(LegendPosition::kNone);
  const RgbImage img = p.renderImage();
  const PlotTransform t = p.transform();
  EXPECT_TRUE(dark(pixelAt(img, t.toPixel(0.5, 0.0))));
  EXPECT_TRUE(dark(pixelAt(img, t.toPixel(1.0, 0.5))));
  EXPECT_TRUE(light(pixelAt(img, t.toPixel(0.5, 0.5))));  // where a straight line would be
}

TEST(Plot, BandsAndErrorBarsCoverYPlusMinusSigma) {
  const std::vector<double> x = {0, 1, 2, 3, 4};
  const std::vector<double> y = {5, 5, 5, 5, 5};
  const std::vector<double> s = {1, 1, 1, 1, 1};
  Plot band;
  band.band("b", x, y, s).yrange(0, 10).grid(false).legend(LegendPosition::kNone);
  const RgbImage bimg = band.renderImage();
  const PlotTransform bt = band.transform();
  const Rgb tinted = pixelAt(bimg, bt.toPixel(2.0, 5.6));
  EXPECT_FALSE(light(tinted, 250));  // inside: tinted
  EXPECT_GT(testing::luminance(tinted), testing::luminance(band.series()[0].color));  // translucent
  EXPECT_TRUE(light(pixelAt(bimg, bt.toPixel(2.0, 6.5)), 250));  // outside: white

  Plot bars;
  bars.errorBars("e", x, y, s, black()).yrange(0, 10).grid(false).legend(LegendPosition::kNone);
  const RgbImage eimg = bars.renderImage();
  const PlotTransform et = bars.transform();
  EXPECT_TRUE(dark(pixelAt(eimg, et.toPixel(2.0, 5.8))));
  EXPECT_TRUE(dark(pixelAt(eimg, et.toPixel(2.0, 4.2))));
  EXPECT_TRUE(light(pixelAt(eimg, et.toPixel(2.0, 6.5))));
  EXPECT_TRUE(light(pixelAt(eimg, et.toPixel(2.5, 5.8))));
}

TEST(Plot, LogAxisIsLinearInDecadesAndSkipsNonPositiveValues) {
  Plot p;
  p.logY().points("p", std::vector<double>{1, 2, 3, 4}, std::vector<double>{1, 10, 1000, -5});
  const PlotTransform t = p.transform();
  EXPECT_TRUE(t.logY());
  EXPECT_DOUBLE_EQ(t.yMin(), 1.0);
  EXPECT_DOUBLE_EQ(t.yMax(), 1000.0);
  EXPECT_NEAR(t.row(1.0) - t.row(10.0), t.row(100.0) - t.row(1000.0), 1e-9);
  EXPECT_TRUE(std::isinf(t.row(0.0)));
  EXPECT_NO_THROW((void)p.renderImage());
  Plot bad;
  bad.logY().yrange(0.0, 10.0);
  EXPECT_THROW((void)bad.layout(), InvalidArgument);
}

TEST(Plot, FixedRangesAreExactAndFarDataIsClipped) {
  Plot p;
  p.line("far", std::vector<double>{0, 1}, std::vector<double>{0, 1e12}, black());
  p.xrange(-1, 2).yrange(0, 10).grid(false).legend(LegendPosition::kNone);
  const PlotTransform t = p.transform();
  EXPECT_DOUBLE_EQ(t.xMin(), -1.0);
  EXPECT_DOUBLE_EQ(t.xMax(), 2.0);
  EXPECT_DOUBLE_EQ(t.yMax(), 10.0);
  const RgbImage img = p.renderImage();
  // The segment leaves the box almost vertically from (0, 0).
  EXPECT_TRUE(dark(pixelAt(img, t.toPixel(0.0, 5.0)), 140));
  EXPECT_TRUE(light(pixelAt(img, t.toPixel(1.0, 5.0))));
}

TEST(Plot, RejectsBadInput) {
  Plot p;
  EXPECT_THROW((void)p.renderImage({100, 100}), InvalidArgument);
  EXPECT_THROW((void)p.renderImage({900, 0}), InvalidArgument);
  EXPECT_THROW((void)p.renderImage({20000, 500}), InvalidArgument);
  EXPECT_THROW(p.line("a", std::vector<double>{1, 2}, std::vector<double>{1}), SizeError);
  EXPECT_THROW(
      p.errorBars("a", std::vector<double>{1}, std::vector<double>{1}, std::vector<double>{-1}),
      InvalidArgument);
  EXPECT_THROW(p.band("a", std::vector<double>{1}, std::vector<double>{1}, std::vector<double>{}),
               SizeError);
  EXPECT_THROW(p.xrange(1, 1), InvalidArgument);
  EXPECT_THROW(p.yrange(0, kNaN), InvalidArgument);
  EXPECT_THROW(p.hline(kNaN), InvalidArgument);
  SeriesOptions o;
  o.lineWidth = 0;
  EXPECT_THROW(p.line("a", std::vector<double>{1}, std::vector<double>{1}, o), InvalidArgument);
  try {
    (void)p.renderImage({100, 100});
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("100x100"), std::string::npos) << e.what();
  }
}

TEST(Plot, SavedPngReadsBackWithTheSameSizeAndPixels) {
  const auto dir = testing::freshDir("plot");
  Plot p("saved");
  p.linePoints("a", std::vector<double>{0, 1, 2}, std::vector<double>{2, 0, 1});
  const auto path = dir / "sub" / "plot.png";
  p.save(path, {640, 400});
  const RgbImage back = testing::readRgbPng(path);
  ASSERT_EQ(back.size(), (Size{640, 400}));
  const RgbImage img = p.renderImage({640, 400});
  const Point2d at = p.transform({640, 400}).toPixel(1.0, 0.0);
  EXPECT_EQ(pixelAt(back, at), pixelAt(img, at));  // colour order survives the round trip
  EXPECT_NE(pixelAt(back, at), colors::kWhite);
  EXPECT_THROW(p.save(dir / "sub" / "plot.png" / "x.png"), IoError);
}

}  // namespace
}  // namespace vsr::report
