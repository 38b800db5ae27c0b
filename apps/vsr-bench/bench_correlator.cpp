// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench correlator: the packed sign correlator against OpenCV on the same images.
#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <benchmark/benchmark.h>

#include "bench.h"
#include "popcount_bound.h"
#include "terrain_texture.h"

#include "vsrover/correlate/correlator.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr::bench {
namespace {

cv::Mat textureImage(cv::Size size) {
  return terrainTexture(size, 42);
}

FrontEndOptions fullResolution() {
  FrontEndOptions o;
  o.subsample = std::nullopt;
  return o;
}

// Sign image and template for a search over an image of `size` (no subsampling: the image is
// already at the size being searched).
struct SearchCase {
  cv::Mat image;
  SignImage signs;
  SignTemplate templ;
  explicit SearchCase(cv::Size size) : image(textureImage(size)) {
    SignFrontEnd fe(fullResolution());
    signs = fe.process(view(image));
    templ = SignTemplate::cut(signs, size.width / 2, size.height / 2);
  }
};

void searchBench(benchmark::State& state, cv::Size size, Kernel kernel) {
  const SearchCase c(size);
  Correlator correlator(kernel);
  for (auto _ : state) {
    Match m = correlator.search(c.templ, c.signs);
    benchmark::DoNotOptimize(m);
  }
  const Rect a = Correlator::validAnchors(c.templ, c.signs);
  state.counters["positions"] = static_cast<double>(a.width) * a.height;
}

void opencvNcc(benchmark::State& state, cv::Size size) {
  const cv::Mat image = textureImage(size);
  const cv::Mat templ = image(cv::Rect(size.width / 2 - 16, size.height / 2 - 16, 32, 32)).clone();
  cv::Mat result;
  for (auto _ : state) {
    cv::matchTemplate(image, templ, result, cv::TM_CCOEFF_NORMED);
    double maxVal = 0.0;
    cv::Point maxLoc;
    cv::minMaxLoc(result, nullptr, &maxVal, nullptr, &maxLoc);
    benchmark::DoNotOptimize(maxLoc);
  }
}

void frontEnd(benchmark::State& state) {
  const cv::Mat image = textureImage(cv::Size(640, 480));
  SignFrontEnd fe;  // 128x120, DoG 10/14, weak mask
  SignImage out;
  for (auto _ : state) {
    fe.process(view(image), out);
    benchmark::DoNotOptimize(out.signRow(0));
  }
}

// The front end's work done with OpenCV: area resize to 128x120, the DoG 10/14 as two box
// filters, the sign as a compare (one byte per pixel, not packed). The buffers are kept between
// calls as the front end keeps its own.
struct OpenCvFrontEnd {
  cv::Mat small;
  cv::Mat inner;
  cv::Mat outer;
  cv::Mat sign;

  void process(const cv::Mat& image) {
    cv::resize(image, small, cv::Size(128, 120), 0, 0, cv::INTER_AREA);
    cv::boxFilter(small, inner, CV_32F, cv::Size(10, 10), cv::Point(-1, -1), true,
                  cv::BORDER_REPLICATE);
    cv::boxFilter(small, outer, CV_32F, cv::Size(14, 14), cv::Point(-1, -1), true,
                  cv::BORDER_REPLICATE);
    cv::compare(inner, outer, sign, cv::CMP_GT);
  }
};

// The same work with OpenCV (unpacked result).
void opencvFrontEnd(benchmark::State& state) {
  const cv::Mat image = textureImage(cv::Size(640, 480));
  OpenCvFrontEnd cvFrontEnd;
  for (auto _ : state) {
    cvFrontEnd.process(image);
    benchmark::DoNotOptimize(cvFrontEnd.sign.data);
  }
}

// Throughput bound: XOR + scalar hardware popcount + add over 512 words in L1.
void popcountBound(benchmark::State& state) {
  std::vector<std::uint64_t> words(512);
  std::mt19937_64 rng(7);
  for (auto& w : words) w = rng();
  const std::uint64_t t = rng();
  for (auto _ : state) {
    benchmark::DoNotOptimize(xorPopcountSum(words.data(), words.size(), t));
  }
  state.counters["words"] = static_cast<double>(words.size());
}

// The goals' ratios, measured pairwise (see pairedRatio).
void pairedSearch(benchmark::State& state, cv::Size size, Kernel kernel) {
  const SearchCase c(size);
  Correlator correlator(kernel);
  const cv::Mat templ =
      c.image(cv::Rect(size.width / 2 - 16, size.height / 2 - 16, 32, 32)).clone();
  cv::Mat result;
  pairedRatio(
      state,
      [&] {
        cv::matchTemplate(c.image, templ, result, cv::TM_CCOEFF_NORMED);
        cv::Point maxLoc;
        cv::minMaxLoc(result, nullptr, nullptr, nullptr, &maxLoc);
        benchmark::DoNotOptimize(maxLoc);
      },
      [&] {
        Match m = correlator.search(c.templ, c.signs);
        benchmark::DoNotOptimize(m);
      });
}

void pairedFrontEnd(benchmark::State& state, bool weakMask) {
  const cv::Mat image = textureImage(cv::Size(640, 480));
  FrontEndOptions options;  // 128x120, DoG 10/14
  options.weakMask = weakMask;
  SignFrontEnd fe(options);
  SignImage out;
  OpenCvFrontEnd cvFrontEnd;
  pairedRatio(
      state,
      [&] {
        cvFrontEnd.process(image);
        benchmark::DoNotOptimize(cvFrontEnd.sign.data);
      },
      [&] {
        fe.process(view(image), out);
        benchmark::DoNotOptimize(out.signRow(0));
      });
}

void registerAll() {
  const cv::Size paper(128, 120);
  const cv::Size vga(640, 480);
  for (Kernel k : availableKernels()) {
    const std::string name(kernelName(k));
    benchmark::RegisterBenchmark(("correlator/search_128x120_32x32/" + name).c_str(),
                                 [=](benchmark::State& s) { searchBench(s, paper, k); })
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("correlator/search_640x480_32x32/auto", [=](benchmark::State& s) {
    searchBench(s, vga, Kernel::kAuto);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/opencv_ncc_128x120_32x32", [=](benchmark::State& s) {
    opencvNcc(s, paper);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/opencv_ncc_640x480_32x32", [=](benchmark::State& s) {
    opencvNcc(s, vga);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/front_end_640x480_to_128x120", &frontEnd)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/opencv_front_end_640x480_to_128x120", &opencvFrontEnd)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/popcount_bound_512_words", &popcountBound);
  benchmark::RegisterBenchmark("correlator/paired_ncc_vs_search_128x120/best",
                               [=](benchmark::State& s) { pairedSearch(s, paper, Kernel::kAuto); })
      ->Unit(benchmark::kMicrosecond);
  if (kernelAvailable(Kernel::kAvx2)) {
    benchmark::RegisterBenchmark(
        "correlator/paired_ncc_vs_search_128x120/avx2",
        [=](benchmark::State& s) { pairedSearch(s, paper, Kernel::kAvx2); })
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("correlator/paired_ncc_vs_search_640x480/best",
                               [=](benchmark::State& s) { pairedSearch(s, vga, Kernel::kAuto); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/paired_opencv_vs_front_end/signs",
                               [](benchmark::State& s) { pairedFrontEnd(s, false); })
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("correlator/paired_opencv_vs_front_end/signs+weak",
                               [](benchmark::State& s) { pairedFrontEnd(s, true); })
      ->Unit(benchmark::kMicrosecond);
}

const std::string kSearch = "correlator/search_128x120_32x32/";
const std::string kBest = kSearch + std::string(kernelName(bestKernel()));

// 32x32 template, two rows per word: 16 XOR-popcounts per position.
double nsPerPosition(const Results& r, const std::string& name) {
  return r.ns(name) / r.counter(name, "positions");
}
double boundPerPosition(const Results& r) {
  const std::string b = "correlator/popcount_bound_512_words";
  return 16.0 * r.ns(b) / r.counter(b, "words");
}

const bool registered = addSubcommand(Subcommand{
    "correlator",
    "sign correlator search and front end vs OpenCV matchTemplate / resize+boxFilter",
    [] {
      cv::setNumThreads(1);  // one core, as the paper's and the anchors' figures
      registerAll();
    },
    {
        pairedSpeedup("search 128x120 vs OpenCV NCC (best kernel)",
                      "correlator/paired_ncc_vs_search_128x120/best", 10.0),
        pairedSpeedup("search 128x120 vs OpenCV NCC (AVX2 kernel)",
                      "correlator/paired_ncc_vs_search_128x120/avx2", 10.0),
        pairedSpeedup("search 640x480 vs OpenCV NCC (best kernel)",
                      "correlator/paired_ncc_vs_search_640x480/best", 10.0),
        pairedSpeedup("front end 640x480->128x120 signs vs OpenCV",
                      "correlator/paired_opencv_vs_front_end/signs", 3.0),
        pairedSpeedup("front end with weak mask too vs OpenCV (signs only)",
                      "correlator/paired_opencv_vs_front_end/signs+weak", 3.0),
        speedup("AVX2 vs scalar kernel (128x120)", "correlator/search_128x120_32x32/scalar",
                "correlator/search_128x120_32x32/avx2", 1.0),
        Ratio{"popcnt kernel: ns per position / scalar popcount bound",
              [](const Results& r) {
                return nsPerPosition(r, kSearch + "popcnt") / boundPerPosition(r);
              },
              2.0, true, "x"},
        Ratio{"best kernel: ns per position / scalar popcount bound",
              [](const Results& r) { return nsPerPosition(r, kBest) / boundPerPosition(r); }, 2.0,
              true, "x"},
    },
    [] {
      return std::vector<std::string>{
          "kernel in use: " + std::string(kernelName(bestKernel())) +
              " (override with VSR_KERNEL=scalar|popcnt|avx2|avx512)",
          "popcount bound: 16 XOR+POPCNT+ADD per 32x32 position (two template rows per word), "
          "timed on 512 words in L1"};
    }});

}  // namespace
}  // namespace vsr::bench
