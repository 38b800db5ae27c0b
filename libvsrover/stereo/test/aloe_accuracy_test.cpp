// SPDX-License-Identifier: GPL-2.0-or-later
// Stereo disparity accuracy on the Middlebury "Aloe" pair (opencv-doc: aloeL.jpg, aloeR.jpg,
// aloeGT.png). Facts checked here rather than assumed:
// - aloeGT.png has the size of the images (1282x1110) and stores the left-image disparity in
//   full-resolution pixels (scale 1: the measured/GT ratio is 1 within 1 %), as 8-bit integers;
//   0 = unknown.
// - Being integers, the ground truth carries up to +-0.5 px of rounding, and two independent
//   matchers (ours and OpenCV's normalised cross-correlation) both find it offset by about
//   +0.25 px with a spread of ~1 px. A 0.5 px goal is therefore measured on a pair whose truth
//   is exact (aloeL warped by a known slanted disparity plane), and on the real pair the test
//   checks 1 px and compares with OpenCV NCC on the same points.
// - "Textured points" are grid points whose template passes the texture test and where a window
//   matcher is well posed: the truth is known under the whole template window and varies by at
//   most 4 px there (no depth discontinuity or occlusion under the template).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/stereo/range_correlator.h"
#include "vsrover_test/data.h"

namespace vsr {
namespace {

struct Stats {
  int points = 0;  // textured points with known truth
  int within05 = 0;
  int within10 = 0;
  int within05Centred = 0;  // within 0.5 px after removing the median (the offset both
                            // matchers share against the integer truth)
  double medianSigned = 0.0;
  double p90Abs = 0.0;
  [[nodiscard]] double f05() const { return points ? static_cast<double>(within05) / points : 0.0; }
  [[nodiscard]] double f05Centred() const {
    return points ? static_cast<double>(within05Centred) / points : 0.0;
  }
  [[nodiscard]] double f10() const { return points ? static_cast<double>(within10) / points : 0.0; }
};

Stats summarise(const std::vector<double>& signedErrors, int points) {
  Stats s;
  s.points = points;
  std::vector<double> e = signedErrors;
  std::vector<double> a;
  for (double v : e) {
    a.push_back(std::abs(v));
    s.within05 += std::abs(v) <= 0.5 ? 1 : 0;
    s.within10 += std::abs(v) <= 1.0 ? 1 : 0;
  }
  if (!e.empty()) {
    std::sort(e.begin(), e.end());
    std::sort(a.begin(), a.end());
    s.medianSigned = e[e.size() / 2];
    s.p90Abs = a[a.size() * 9 / 10];
    for (double v : e) s.within05Centred += std::abs(v - s.medianSigned) <= 0.5 ? 1 : 0;
  }
  return s;
}

void print(const char* label, const Stats& s) {
  char p90[32];
  std::snprintf(p90, sizeof p90, s.p90Abs < 1e6 ? "%6.3f" : "  (>10%% fail)",
                s.p90Abs < 1e6 ? s.p90Abs : 0.0);
  std::printf("| %-42s | %6d | %6.1f %% | %6.1f %% | %+7.3f | %6s | %6.1f %% |\n", label, s.points,
              100.0 * s.f05(), 100.0 * s.f10(), s.medianSigned, p90, 100.0 * s.f05Centred());
}

struct Aloe {
  cv::Mat left = test::loadGrayMat(test::dataFile("aloeL.jpg"));
  cv::Mat right = test::loadGrayMat(test::dataFile("aloeR.jpg"));
  cv::Mat gt = cv::imread(test::dataFile("aloeGT.png").string(), cv::IMREAD_UNCHANGED);
};

// Grid of points where the truth is known: x >= 260 so that the match (disparity <= 211) lies
// inside the right image. With a window (camera pixels), only points where the truth is known
// everywhere under it and spans at most 4 px.
std::vector<cv::Point> gridPoints(const cv::Mat& gt, cv::Size window = {1, 1}) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, window);
  cv::Mat lo;
  cv::Mat hi;
  cv::erode(gt, lo, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::dilate(gt, hi, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  std::vector<cv::Point> p;
  for (int y = 40; y < gt.rows - 40; y += 25) {
    for (int x = 260; x < gt.cols - 40; x += 25) {
      const int l = lo.at<std::uint8_t>(y, x);
      if (gt.at<std::uint8_t>(y, x) != 0 && l != 0 && hi.at<std::uint8_t>(y, x) - l <= 4) {
        p.emplace_back(x, y);
      }
    }
  }
  return p;
}

// Measures every point; errors against truth(x, y). Points whose template is not textured (or
// does not fit) are not counted; every other failure counts as an error.
template <class Truth>
Stats measure(const RangeCorrelatorOptions& o, const cv::Mat& l, const cv::Mat& r,
              const std::vector<cv::Point>& points, Truth truth, std::vector<int>* used = nullptr) {
  RangeCorrelator rc(o);
  rc.setImages(view(l), view(r));
  std::vector<double> errors;
  int n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point p = points[i];
    const DisparityMeasurement m =
        rc.measure(Point2d{static_cast<double>(p.x), static_cast<double>(p.y)});
    if (m.status == DisparityStatus::kLowTexture || m.status == DisparityStatus::kOutsideImage)
      continue;
    ++n;
    if (used) used->push_back(static_cast<int>(i));
    errors.push_back(m.valid ? m.disparity - truth(p) : 1e9);
  }
  return summarise(errors, n);
}

TEST(AloeAccuracy, GroundTruthScaleIsFullResolutionPixels) {
  const Aloe a;
  ASSERT_EQ(a.gt.type(), CV_8UC1) << "aloeGT.png should be 8-bit grey";
  ASSERT_EQ(a.gt.size(), a.left.size()) << "GT and images differ in size";
  ASSERT_EQ(a.left.size(), a.right.size());
  RangeCorrelatorOptions o = RangeCorrelatorOptions::fullResolution();
  o.minDisparity = 0.0;
  o.maxDisparity = 240.0;
  RangeCorrelator rc(o);
  rc.setImages(view(a.left), view(a.right));
  std::vector<double> ratio;
  for (const cv::Point p : gridPoints(a.gt)) {
    const DisparityMeasurement m =
        rc.measure(Point2d{static_cast<double>(p.x), static_cast<double>(p.y)});
    if (m.valid) ratio.push_back(m.disparity / a.gt.at<std::uint8_t>(p));
  }
  ASSERT_GT(ratio.size(), 300U);
  std::sort(ratio.begin(), ratio.end());
  const double median = ratio[ratio.size() / 2];
  std::printf("aloe: measured / GT disparity, median over %zu points: %.4f\n", ratio.size(),
              median);
  EXPECT_NEAR(median, 1.0, 0.01);
}

TEST(AloeAccuracy, FullResolutionAgainstGroundTruthAndOpenCvNcc) {
  const Aloe a;
  // Template windows in camera pixels: 48x48 at full resolution; 32x32 working pixels at
  // 128x120 of 1282x1110 = 320x296.
  const std::vector<cv::Point> points = gridPoints(a.gt, cv::Size(49, 49));
  // No 320x296 window on Aloe is free of depth discontinuities: the 128x120 mode and a second
  // full-resolution row are scored on every textured grid point with known truth at its centre.
  const std::vector<cv::Point> pointsAll = gridPoints(a.gt);
  const auto gtAt = [&](cv::Point p) { return static_cast<double>(a.gt.at<std::uint8_t>(p)); };
  RangeCorrelatorOptions full = RangeCorrelatorOptions::fullResolution();
  full.minDisparity = 0.0;
  full.maxDisparity = 240.0;
  RangeCorrelatorOptions low;  // the paper's 128x120, 32x32
  low.minDisparity = 0.0;
  low.maxDisparity = 240.0;
  std::vector<int> used;
  const Stats sFull = measure(full, a.left, a.right, points, gtAt, &used);
  const Stats sLow = measure(low, a.left, a.right, pointsAll, gtAt);
  const Stats sFullAll = measure(full, a.left, a.right, pointsAll, gtAt);

  // OpenCV TM_CCOEFF_NORMED with a 49x49 grey template and a parabola peak, same points.
  std::vector<double> ncc;
  const int h = 24;
  for (const int i : used) {
    const cv::Point p = points[static_cast<std::size_t>(i)];
    if (p.x - h < 0 || p.y - h < 0 || p.x + h >= a.left.cols || p.y + h + 2 >= a.left.rows ||
        p.y - h - 2 < 0) {
      ncc.push_back(1e9);
      continue;
    }
    const cv::Mat t = a.left(cv::Rect(p.x - h, p.y - h, 2 * h + 1, 2 * h + 1));
    const int x0 = std::max(0, p.x - h - 240);
    const cv::Mat band = a.right(cv::Rect(x0, p.y - h, p.x + h + 1 - x0, 2 * h + 1));
    cv::Mat res;
    cv::matchTemplate(band, t, res, cv::TM_CCOEFF_NORMED);
    cv::Point mx;
    cv::minMaxLoc(res, nullptr, nullptr, nullptr, &mx);
    double off = 0.0;
    if (mx.x > 0 && mx.x + 1 < res.cols) {
      const double l = res.at<float>(0, mx.x - 1);
      const double c = res.at<float>(0, mx.x);
      const double r = res.at<float>(0, mx.x + 1);
      if (l - 2 * c + r < 0) off = 0.5 * (l - r) / (l - 2 * c + r);
    }
    ncc.push_back(p.x - (x0 + mx.x + h + off) - gtAt(p));
  }
  const Stats sNcc = summarise(ncc, static_cast<int>(ncc.size()));

  std::printf("\nAloe vs its integer ground truth (textured points on a 25 px grid):\n");
  std::printf("| %-42s | %6s | %8s | %8s | %7s | %6s | %8s |\n", "mode", "points", "<=0.5 px",
              "<=1 px", "median", "p90|e|", "<=0.5 px about the median");
  print("full res 48x48 DoG 4/8 (well-posed points)", sFull);
  print("OpenCV NCC 49x49 (same points)", sNcc);
  print("full res 48x48 DoG 4/8 (all points)", sFullAll);
  print("128x120 32x32 (all points)", sLow);

  ASSERT_GT(sFull.points, 500);
  EXPECT_GE(sFull.f10(), 0.90);
  EXPECT_LE(std::abs(sFull.medianSigned), 0.5);
  EXPECT_GE(sFull.f05(), 0.9 * sNcc.f05());  // as good as NCC against the same quantised truth
  // 128x120 on a 1282x1110 image: 10 camera pixels per working pixel, windows across depth
  // edges: only a coarse check.
  ASSERT_GT(sLow.points, 300);
  EXPECT_LE(std::abs(sLow.medianSigned), 1.0);
}

TEST(AloeAccuracy, HalfPixelOnAloeTextureWithExactTruth) {
  const Aloe a;
  // Right view of a slanted plane: right(xr, y) = left(xr + D(xr, y), y), D = a + b xr + c y.
  const double da = 60.0;
  const double db = 30.0 / a.left.cols;
  const double dc = 15.0 / a.left.rows;
  cv::Mat mapX(a.left.size(), CV_32F);
  cv::Mat mapY(a.left.size(), CV_32F);
  for (int y = 0; y < a.left.rows; ++y) {
    for (int x = 0; x < a.left.cols; ++x) {
      mapX.at<float>(y, x) = static_cast<float>(x + da + db * x + dc * y);
      mapY.at<float>(y, x) = static_cast<float>(y);
    }
  }
  cv::Mat right;
  cv::remap(a.left, right, mapX, mapY, cv::INTER_CUBIC, cv::BORDER_REPLICATE);
  cv::Mat noise(right.size(), CV_16S);
  cv::randn(noise, 0, 1.5);
  cv::Mat r16;
  right.convertTo(r16, CV_16S);
  cv::Mat noisy;
  cv::add(r16, noise, r16);
  r16.convertTo(noisy, CV_8U);
  // Left point xl sees the right point xr with xl = xr + D(xr, y).
  const auto truth = [&](cv::Point p) {
    const double xr = (p.x - da - dc * p.y) / (1.0 + db);
    return p.x - xr;
  };
  std::vector<cv::Point> points;
  for (int y = 40; y < a.left.rows - 40; y += 25) {
    for (int x = 200; x < a.left.cols - 40; x += 25) points.emplace_back(x, y);
  }
  RangeCorrelatorOptions full = RangeCorrelatorOptions::fullResolution();
  full.minDisparity = 0.0;
  full.maxDisparity = 160.0;
  RangeCorrelatorOptions low;
  low.minDisparity = 0.0;
  low.maxDisparity = 160.0;
  const Stats sFull = measure(full, a.left, noisy, points, truth);
  const Stats sLow = measure(low, a.left, noisy, points, truth);
  std::printf("\nAloe texture, exact truth (slanted plane, 60-105 px, noise 1.5):\n");
  std::printf("| %-42s | %6s | %8s | %8s | %7s | %6s | %8s |\n", "mode", "points", "<=0.5 px",
              "<=1 px", "median", "p90|e|", "<=0.5 px about the median");
  print("full resolution, 48x48, DoG 4/8", sFull);
  print("128x120, 32x32, DoG 10/14", sLow);
  ASSERT_GT(sFull.points, 500);
  EXPECT_GE(sFull.f05(), 0.90);
  ASSERT_GT(sLow.points, 500);
  EXPECT_LE(std::abs(sLow.medianSigned), 1.0);
  EXPECT_GE(sLow.f10(), 0.4);
}

}  // namespace
}  // namespace vsr
