// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench tracker: cost of one vsrSignCorrelationTracker::track() on 640x480 frames (default
// options and the paper preset), against OpenCV CSRT and KCF on the same frames, one core.
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>

#include <benchmark/benchmark.h>

#include "bench.h"
#include "terrain_texture.h"

#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover/track/sign_correlation_tracker.h"

namespace vsr::bench {
namespace {

// A 640x480 sequence over a terrain-like scene (smoothed noise at two scales, 1400x1100): the
// camera pans 3 px/frame to the right and 1 px/frame down and (approach) magnifies by 1%/frame,
// then comes back (ping-pong), so that cycling through it keeps the motion continuous.
struct Sequence {
  std::vector<cv::Mat> frames;
  std::vector<cv::Mat> bgr;
  cv::Point2d start;
  Sequence(bool approach) {
    const cv::Mat scene = terrainTexture(cv::Size(1400, 1100), 7);
    const int n = 40;
    std::vector<cv::Mat> forward;
    const cv::Point2d p(700.0, 550.0);  // scene point the camera follows, at the image centre
    for (int k = 0; k < n; ++k) {
      const double s = approach ? std::pow(1.01, k) : 1.0;
      const cv::Point2d c(319.5 - 3.0 * k * 0.2, 239.5 - 1.0 * k * 0.2);
      const cv::Point2d q(p.x + 3.0 * k, p.y + 1.0 * k);
      const cv::Matx23d M(s, 0, c.x - s * q.x, 0, s, c.y - s * q.y);
      cv::Mat f;
      cv::warpAffine(scene, f, cv::Mat(M), cv::Size(640, 480), cv::INTER_LINEAR,
                     cv::BORDER_REFLECT101);
      forward.push_back(f);
    }
    frames = forward;
    for (int k = n - 2; k > 0; --k) frames.push_back(forward[static_cast<std::size_t>(k)]);
    for (const auto& f : frames) {
      cv::Mat c;
      cv::cvtColor(f, c, cv::COLOR_GRAY2BGR);
      bgr.push_back(c);
    }
    start = cv::Point2d(319.5, 239.5);
  }
};

const Sequence& pan() {
  static const Sequence s(false);
  return s;
}
const Sequence& approach() {
  static const Sequence s(true);
  return s;
}

void signTracker(benchmark::State& state, const Sequence& seq, const TrackerOptions& o) {
  vsrSignCorrelationTracker t(o);
  t.initTracking(view(seq.frames[0]), Point2d{seq.start.x, seq.start.y});
  std::size_t k = 1;
  long held = 0;
  long n = 0;
  for (auto _ : state) {
    const TrackResult r = t.trackFrame(view(seq.frames[k]));
    benchmark::DoNotOptimize(r);
    held += (r.state == TrackState::kTracking || r.state == TrackState::kWeak) ? 1 : 0;
    ++n;
    k = (k + 1) % seq.frames.size();
  }
  state.counters["held_fraction"] =
      n > 0 ? static_cast<double>(held) / static_cast<double>(n) : 0.0;
}

void frontEnd(benchmark::State& state) {
  SignFrontEnd fe;
  SignImage out;
  std::size_t k = 0;
  for (auto _ : state) {
    fe.process(view(pan().frames[k]), out);
    benchmark::DoNotOptimize(out.signRow(0));
    k = (k + 1) % pan().frames.size();
  }
}

void openCvTracker(benchmark::State& state, const Sequence& seq, bool csrt) {
  cv::Ptr<cv::Tracker> t;
  if (csrt) {
    t = cv::TrackerCSRT::create();
  } else {
    t = cv::TrackerKCF::create();
  }
  t->init(seq.bgr[0], cv::Rect(280, 200, 80, 80));
  std::size_t k = 1;
  long held = 0;
  long n = 0;
  for (auto _ : state) {
    cv::Rect box;
    const bool ok = t->update(seq.bgr[k], box);
    benchmark::DoNotOptimize(box);
    held += ok ? 1 : 0;
    ++n;
    k = (k + 1) % seq.bgr.size();
  }
  state.counters["held_fraction"] =
      n > 0 ? static_cast<double>(held) / static_cast<double>(n) : 0.0;
}

void registerAll() {
  benchmark::RegisterBenchmark("tracker/sign_default_640x480_pan", [](benchmark::State& s) {
    signTracker(s, pan(), TrackerOptions{});
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("tracker/sign_default_640x480_approach", [](benchmark::State& s) {
    signTracker(s, approach(), TrackerOptions{});
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("tracker/sign_paper_640x480_pan", [](benchmark::State& s) {
    signTracker(s, pan(), TrackerOptions::paper());
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("tracker/front_end_640x480_to_128x120", &frontEnd)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("tracker/opencv_csrt_640x480_approach", [](benchmark::State& s) {
    openCvTracker(s, approach(), true);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("tracker/opencv_kcf_640x480_approach", [](benchmark::State& s) {
    openCvTracker(s, approach(), false);
  })->Unit(benchmark::kMillisecond);
}

double msPerTrack(const Results& r) {
  return r.ns("tracker/sign_default_640x480_approach") / 1e6;
}

const bool registered = addSubcommand(Subcommand{
    "tracker",
    "vsrSignCorrelationTracker::track() on 640x480 frames vs OpenCV CSRT and KCF (one core)",
    [] {
      cv::setNumThreads(1);  // one core, as the and the anchors' figures
      registerAll();
    },
    {
        speedup("default track() vs OpenCV CSRT (approach)", "tracker/opencv_csrt_640x480_approach",
                "tracker/sign_default_640x480_approach", 10.0),
        speedup("default track() vs OpenCV KCF (approach)", "tracker/opencv_kcf_640x480_approach",
                "tracker/sign_default_640x480_approach", 1.0),
        Ratio{"default track() per 640x480 frame (approach)", &msPerTrack, 1.0, true, " ms"},
        Ratio{"default track() / front end alone (pan)",
              [](const Results& r) {
                return r.ns("tracker/sign_default_640x480_pan") /
                       r.ns("tracker/front_end_640x480_to_128x120");
              },
              4.0, true, "x"},
        Ratio{"default / paper preset track() (pan)",
              [](const Results& r) {
                return r.ns("tracker/sign_default_640x480_pan") /
                       r.ns("tracker/sign_paper_640x480_pan");
              },
              4.0, true, "x"},
    },
    [] {
      return std::vector<std::string>{
          "sequences: terrain-like noise, pan 3x1 px/frame (approach: +1% scale/frame), ping-pong",
          "CSRT/KCF: 80x80 box, default parameters, grey frames given as BGR"};
    }});

}  // namespace
}  // namespace vsr::bench
