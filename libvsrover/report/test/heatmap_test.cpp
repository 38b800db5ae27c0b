// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/heatmap.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"
#include "vsrover/correlate/correlator.h"
#include "vsrover/report/surface_png.h"

namespace vsr::report {
namespace {

Image<double> gradient(int w, int h) {
  Image<double> v(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) v(x, y) = x + 0.5 * y;
  }
  return v;
}

TEST(Heatmap, ColourRisesFromMinToMaxAlongViridis) {
  const Image<double> v = gradient(20, 10);
  const RenderedHeatmap r = renderHeatmap(v);
  EXPECT_EQ(r.scale, 480 / 20);
  EXPECT_EQ(r.cells.width, 20 * r.scale);
  EXPECT_EQ(r.cells.height, 10 * r.scale);
  EXPECT_GE(r.image.width(), r.cells.right());
  EXPECT_DOUBLE_EQ(r.minValue, 0.0);
  EXPECT_DOUBLE_EQ(r.maxValue, 19.0 + 4.5);
  const Rgb lo = testing::pixelAt(r.image, r.toPixel({0, 0}));
  const Rgb mid = testing::pixelAt(r.image, r.toPixel({10, 5}));
  const Rgb hi = testing::pixelAt(r.image, r.toPixel({19, 9}));
  EXPECT_GT(testing::distance(lo, hi), 200);
  EXPECT_LT(testing::luminance(lo), testing::luminance(mid));  // viridis gets lighter
  EXPECT_LT(testing::luminance(mid), testing::luminance(hi));
  // Every pixel of a cell has the cell's colour (nearest-neighbour blocks).
  const Point2d c = r.toPixel({7, 3});
  const Rgb centre = testing::pixelAt(r.image, c);
  EXPECT_EQ(testing::pixelAt(r.image, {c.x - r.scale / 2.0 + 0.5, c.y - r.scale / 2.0 + 0.5}),
            centre);
  // The colour bar shows the lowest colour at its bottom and the highest at its top.
  bool foundBar = false;
  for (int x = r.cells.right() + 1; x < r.image.width() && !foundBar; ++x) {
    foundBar = testing::distance(r.image(x, r.cells.y + 1), hi) < 20;
  }
  EXPECT_TRUE(foundBar);
}

TEST(Heatmap, IntegerFloatAndDoubleInputsRenderAlike) {
  Image<std::int32_t> i(8, 6);
  Image<float> f(8, 6);
  Image<double> d(8, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      i(x, y) = 500 + 10 * x - 3 * y;
      f(x, y) = static_cast<float>(i(x, y));
      d(x, y) = i(x, y);
    }
  }
  const RenderedHeatmap ri = renderHeatmap(i);
  const RenderedHeatmap rf = renderHeatmap(f);
  const RenderedHeatmap rd = renderHeatmap(d);
  ASSERT_EQ(ri.image.size(), rd.image.size());
  ASSERT_EQ(rf.image.size(), rd.image.size());
  EXPECT_EQ(ri.image(ri.cells.x + 5, ri.cells.y + 5), rd.image(rd.cells.x + 5, rd.cells.y + 5));
  EXPECT_EQ(rf.image(rf.cells.right() - 3, rf.cells.y + 5),
            rd.image(rd.cells.right() - 3, rd.cells.y + 5));
}

TEST(Heatmap, MissingAndOutOfRangeCellsAreCounted) {
  Image<double> v = gradient(6, 4);
  v(2, 2) = std::nan("");
  HeatmapOptions o;
  o.minValue = 1.0;
  o.maxValue = 4.0;
  const RenderedHeatmap r = renderHeatmap(v, o);
  EXPECT_EQ(r.missing, 1);
  int outside = 0;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x)
      outside += (std::isfinite(v(x, y)) && (v(x, y) < 1.0 || v(x, y) > 4.0)) ? 1 : 0;
  }
  EXPECT_EQ(r.outOfRange, outside);
  EXPECT_GT(outside, 0);
  // Saturated cells take the end colours.
  EXPECT_EQ(testing::pixelAt(r.image, r.toPixel({0, 0})),
            testing::pixelAt(r.image, r.toPixel({1, 0})));
  // The missing cell is grey, unlike its neighbours.
  const Rgb miss = testing::pixelAt(r.image, r.toPixel({2, 2}));
  EXPECT_EQ(miss.r, miss.g);
  EXPECT_EQ(miss.g, miss.b);

  HeatmapOptions bad;
  bad.minValue = 3.0;
  bad.maxValue = 3.0;
  EXPECT_THROW((void)renderHeatmap(v, bad), InvalidArgument);
  bad = HeatmapOptions{};
  bad.scale = 65;
  EXPECT_THROW((void)renderHeatmap(v, bad), InvalidArgument);
  EXPECT_THROW((void)renderHeatmap(Image<double>{}), InvalidArgument);
  // A flat field renders (mid colour) instead of dividing by zero.
  EXPECT_NO_THROW((void)renderHeatmap(Image<double>(3, 3, 7.0)));
}

TEST(Heatmap, MarkersAreDrawnAtTheirCells) {
  const Image<double> v = gradient(30, 30);
  HeatmapOptions o;
  o.colormap = Colormap::kGray;
  const RenderedHeatmap plain = renderHeatmap(v, o);
  o.markers.push_back(HeatmapMarker{{4, 25}, "peak", Rgb{255, 0, 255}});
  const RenderedHeatmap marked = renderHeatmap(v, o);
  const Point2d p = marked.toPixel({4, 25});
  EXPECT_LT(testing::distance(testing::pixelAt(marked.image, p), Rgb{255, 0, 255}), 60);
  EXPECT_NE(testing::pixelAt(plain.image, p), testing::pixelAt(marked.image, p));
  // Far from the marker nothing changed.
  EXPECT_EQ(testing::pixelAt(plain.image, plain.toPixel({25, 4})),
            testing::pixelAt(marked.image, marked.toPixel({25, 4})));
}

TEST(Heatmap, CorrelationSurfaceShowsTheBestPeakBrightest) {
  const Size size{96, 80};
  SignImage img(size, false, SignImageInfo{size, DogOptions{}, 0.0});
  std::mt19937 rng(3);
  std::bernoulli_distribution coin(0.5);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) img.setSign(x, y, coin(rng));
  }
  const SignTemplate t = SignTemplate::cut(img, 40, 30);
  Correlator correlator;
  const Match m = correlator.search(t, img);
  ASSERT_EQ(m.best.x, 40);
  ASSERT_EQ(m.best.y, 30);
  const CorrelationSurface& s = correlator.surface();

  const RenderedHeatmap unmarked = renderSurface(s);
  const Point2d bestCell{static_cast<double>(m.best.x - s.anchors.x),
                         static_cast<double>(m.best.y - s.anchors.y)};
  const double bestLum =
      testing::luminance(testing::pixelAt(unmarked.image, unmarked.toPixel(bestCell)));
  for (int j = 0; j < s.anchors.height; j += 3) {
    for (int i = 0; i < s.anchors.width; i += 3) {
      if (i == bestCell.x && j == bestCell.y) continue;
      ASSERT_LT(testing::luminance(
                    testing::pixelAt(unmarked.image, unmarked.toPixel({double(i), double(j)}))),
                bestLum)
          << i << "," << j;
    }
  }
  EXPECT_DOUBLE_EQ(unmarked.maxValue, 1024.0);

  const auto path = testing::freshDir("surface") / "surface.png";
  saveSurface(path, s, &m);
  const RgbImage back = testing::readRgbPng(path);
  const RenderedHeatmap marked = renderSurface(s, &m);
  EXPECT_EQ(back.size(), marked.image.size());
  // The white best-peak cross sits on the best cell.
  EXPECT_TRUE(testing::light(testing::pixelAt(back, marked.toPixel({m.position.x - s.anchors.x,
                                                                    m.position.y - s.anchors.y})),
                             230));
  EXPECT_THROW((void)renderSurface(CorrelationSurface{}), InvalidArgument);
}

}  // namespace
}  // namespace vsr::report
