// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/report/figure.h"

#include <gtest/gtest.h>

#include "test_util.h"

#include "vsrover/core/error.h"

namespace vsr::report {
namespace {

TEST(Figure, PanelsAreThePlotsRenderedAtTheCellSize) {
  Plot curve("curve");
  curve.line("d", std::vector<double>{1, 2, 4, 8}, std::vector<double>{40, 20, 10, 5});
  Plot residual("residual");
  residual.points("r", std::vector<double>{1, 2, 4, 8}, std::vector<double>{0.1, -0.2, 0.05, 0});
  residual.hline(0.0);

  Figure fig(2, 2, "calibration");
  fig.set(0, 0, curve);
  fig.at(1, 1) = residual;
  const Size cell{400, 300};
  EXPECT_EQ(fig.imageSize(cell), (Size{800, 600 + Figure::kTitleHeight}));
  const RgbImage page = fig.renderImage(cell);
  ASSERT_EQ(page.size(), fig.imageSize(cell));

  const RgbImage alone = residual.renderImage(cell);
  const Rect r = fig.cellRect(1, 1, cell);
  int differing = 0;
  for (int y = 0; y < cell.height; ++y) {
    for (int x = 0; x < cell.width; ++x) differing += page(r.x + x, r.y + y) == alone(x, y) ? 0 : 1;
  }
  EXPECT_EQ(differing, 0);

  // Cell (0, 1) was never set: blank.
  EXPECT_FALSE(fig.has(0, 1));
  const Rect blank = fig.cellRect(0, 1, cell);
  bool allWhite = true;
  for (int y = blank.y; y < blank.bottom(); ++y) {
    for (int x = blank.x; x < blank.right(); ++x)
      allWhite = allWhite && page(x, y) == colors::kWhite;
  }
  EXPECT_TRUE(allWhite);

  // The title band has ink.
  bool titleInk = false;
  for (int x = 0; x < page.width(); ++x)
    titleInk = titleInk || testing::dark(page(x, Figure::kTitleHeight / 2));
  EXPECT_TRUE(titleInk);
}

TEST(Figure, SavesOnePngAndRejectsBadCells) {
  Figure fig(2, 1);
  fig.at(0, 0).line("a", std::vector<double>{0, 1}, std::vector<double>{0, 1});
  fig.at(1, 0).points("b", std::vector<double>{0, 1}, std::vector<double>{1, 0});
  const auto path = testing::freshDir("figure") / "fig.png";
  fig.save(path, {300, 200});
  const RgbImage back = testing::readRgbPng(path);
  EXPECT_EQ(back.size(), (Size{300, 400}));

  EXPECT_THROW((void)fig.at(2, 0), InvalidArgument);
  EXPECT_THROW((void)fig.at(0, -1), InvalidArgument);
  EXPECT_THROW(Figure(0, 1), InvalidArgument);
  EXPECT_THROW(Figure(1, Figure::kMaxCells + 1), InvalidArgument);
  EXPECT_THROW((void)fig.renderImage({10, 10}), InvalidArgument);
}

}  // namespace
}  // namespace vsr::report
