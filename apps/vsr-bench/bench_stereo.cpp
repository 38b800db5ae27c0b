// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench stereo: one range measurement (left template along the right image's epipolar band)
// against OpenCV on the same band (matchTemplate, normalised cross-correlation) and against a
// dense OpenCV StereoBM disparity map of the whole pair (what a dense method pays per frame).
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <benchmark/benchmark.h>

#include "bench.h"
#include "terrain_texture.h"

#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/stereo/range_correlator.h"

namespace vsr::bench {
namespace {

// A terrain-like pair: smoothed noise at two scales, the right view shifted by 40.3 px.
struct Pair {
  cv::Mat left;
  cv::Mat right;
  Pair() {
    const cv::Mat wide = terrainTexture(cv::Size(700, 480), 42);
    left = wide(cv::Rect(0, 0, 640, 480)).clone();
    const cv::Matx23d shift(1, 0, -40.3, 0, 1, 0);
    cv::Mat moved;
    cv::warpAffine(wide, moved, cv::Mat(shift), wide.size(), cv::INTER_CUBIC, cv::BORDER_REPLICATE);
    right = moved(cv::Rect(0, 0, 640, 480)).clone();
  }
};

const Pair& pair() {
  static const Pair p;
  return p;
}

const Point2d kPoint{400.0, 240.0};

// Band search only (the front end already ran, as when the tracker's sign images are reused).
void rangeSearch(benchmark::State& state, RangeCorrelatorOptions o) {
  RangeCorrelator rc(o);
  rc.setImages(view(pair().left), view(pair().right));
  for (auto _ : state) {
    DisparityMeasurement m = rc.measure(kPoint);
    benchmark::DoNotOptimize(m);
  }
  const DisparityMeasurement m = rc.measure(kPoint);
  state.counters["positions"] =
      static_cast<double>(m.match.searched.width) * m.match.searched.height;
  state.counters["disparity"] = m.disparity;
}

// Front end of both images + band search: one range cycle from camera images.
void rangeCycle(benchmark::State& state, RangeCorrelatorOptions o) {
  RangeCorrelator rc(o);
  for (auto _ : state) {
    DisparityMeasurement m = rc.measure(view(pair().left), view(pair().right), kPoint);
    benchmark::DoNotOptimize(m);
  }
}

// OpenCV NCC of the same template over the same band: `scale` = camera pixels per working
// pixel (5 and 4 for 128x120), templates `side` working pixels, disparities 0..256 px.
void opencvBand(benchmark::State& state, bool subsampled, int side) {
  cv::Mat l = pair().left;
  cv::Mat r = pair().right;
  double sx = 1.0;
  double sy = 1.0;
  if (subsampled) {
    cv::resize(pair().left, l, cv::Size(128, 120), 0, 0, cv::INTER_AREA);
    cv::resize(pair().right, r, cv::Size(128, 120), 0, 0, cv::INTER_AREA);
    sx = 5.0;
    sy = 4.0;
  }
  const int x = static_cast<int>(kPoint.x / sx);
  const int y = static_cast<int>(kPoint.y / sy);
  const int vy = static_cast<int>(std::ceil(8.0 / sy));
  const int dmax = static_cast<int>(256.0 / sx);
  const cv::Mat templ = l(cv::Rect(x - side / 2, y - side / 2, side, side));
  const int x0 = std::max(0, x - side / 2 - dmax);
  const cv::Mat band = r(cv::Rect(x0, y - side / 2 - vy, x + side / 2 - x0 + 8, side + 2 * vy));
  cv::Mat result;
  for (auto _ : state) {
    cv::matchTemplate(band, templ, result, cv::TM_CCOEFF_NORMED);
    cv::Point best;
    cv::minMaxLoc(result, nullptr, nullptr, nullptr, &best);
    benchmark::DoNotOptimize(best);
  }
  state.counters["positions"] = static_cast<double>(result.total());
}

// Dense OpenCV block matching over the whole 640x480 pair (256 disparities, 21x21 blocks).
void opencvStereoBm(benchmark::State& state) {
  cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(256, 21);
  cv::Mat disp;
  for (auto _ : state) {
    bm->compute(pair().left, pair().right, disp);
    benchmark::DoNotOptimize(disp.data);
  }
}

RangeCorrelatorOptions paper() {
  RangeCorrelatorOptions o;
  o.minDisparity = 0.0;
  return o;
}

RangeCorrelatorOptions full() {
  RangeCorrelatorOptions o = RangeCorrelatorOptions::fullResolution();
  o.minDisparity = 0.0;
  return o;
}

void registerAll() {
  benchmark::RegisterBenchmark("stereo/band_search_128x120_32x32", [](benchmark::State& s) {
    rangeSearch(s, paper());
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/band_search_full_48x48", [](benchmark::State& s) {
    rangeSearch(s, full());
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/opencv_ncc_band_128x120_32x32", [](benchmark::State& s) {
    opencvBand(s, true, 32);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/opencv_ncc_band_full_48x48", [](benchmark::State& s) {
    opencvBand(s, false, 48);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/range_cycle_128x120", [](benchmark::State& s) {
    rangeCycle(s, paper());
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/range_cycle_128x120_roll", [](benchmark::State& s) {
    RangeCorrelatorOptions o = paper();
    o.rollDeg = 0.6;
    rangeCycle(s, o);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/range_cycle_full", [](benchmark::State& s) {
    rangeCycle(s, full());
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("stereo/opencv_stereobm_640x480_dense", &opencvStereoBm)
      ->Unit(benchmark::kMicrosecond);
}

const bool registered = addSubcommand(Subcommand{
    "stereo",
    "range correlation along the epipolar band vs OpenCV NCC on the band and dense StereoBM",
    [] {
      cv::setNumThreads(1);
      registerAll();
    },
    {
        speedup("band search 128x120 vs OpenCV NCC on the same band",
                "stereo/opencv_ncc_band_128x120_32x32", "stereo/band_search_128x120_32x32", 10.0),
        speedup("band search full-res 48x48 vs OpenCV NCC on the same band",
                "stereo/opencv_ncc_band_full_48x48", "stereo/band_search_full_48x48", 5.0),
        speedup("range cycle 128x120 (front end + search) vs dense StereoBM",
                "stereo/opencv_stereobm_640x480_dense", "stereo/range_cycle_128x120", 50.0),
        speedup("range cycle 128x120 with roll correction vs dense StereoBM",
                "stereo/opencv_stereobm_640x480_dense", "stereo/range_cycle_128x120_roll", 10.0),
        speedup("range cycle full-res vs dense StereoBM", "stereo/opencv_stereobm_640x480_dense",
                "stereo/range_cycle_full", 10.0),
    },
    {}});

}  // namespace
}  // namespace vsr::bench
