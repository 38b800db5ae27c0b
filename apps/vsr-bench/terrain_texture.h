// SPDX-License-Identifier: GPL-2.0-or-later
// A terrain-like test image for the benchmarks: smoothed Gaussian noise at two scales (fine
// grain over larger blotches), deterministic for a seed. Timings do not depend on content, but
// the project's code and its baselines must see the same, textured pixels.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vsr::bench {

inline cv::Mat terrainTexture(cv::Size size, int seed) {
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat fine;
  cv::Mat coarse;
  cv::GaussianBlur(noise, fine, cv::Size(0, 0), 1.5);
  cv::GaussianBlur(noise, coarse, cv::Size(0, 0), 6.0);
  const cv::Mat mix = fine * 60.0 + coarse * 200.0 + 128.0;
  cv::Mat out;
  mix.convertTo(out, CV_8U);
  return out;
}

}  // namespace vsr::bench
