// SPDX-License-Identifier: GPL-2.0-or-later
// Example of vsrSignCorrelationTracker (referenced from sign_correlation_tracker.h).
//
// Builds a textured 640x480 scene, designates a point, then moves the camera (the scene shifts
// by a known amount each frame) and tracks it, headless. Prints one line per frame and exits
// with status 0 when the final error is below 2 pixels.
//
//   vsr_track_example            # 30 frames
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpTrackingException.h>

#include "vsrover/track/sign_correlation_tracker.h"

namespace {

// A large terrain-like texture: white noise smoothed at two scales (box blurs).
std::vector<double> terrain(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> a(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (double& v : a) v = n(rng);
  auto blur = [&](const std::vector<double>& src, int r) {
    std::vector<double> tmp(src.size());
    std::vector<double> out(src.size());
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double s = 0.0;
        for (int k = -r; k <= r; ++k)
          s += src[static_cast<std::size_t>(y * w + std::clamp(x + k, 0, w - 1))];
        tmp[static_cast<std::size_t>(y * w + x)] = s / (2 * r + 1);
      }
    }
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double s = 0.0;
        for (int k = -r; k <= r; ++k)
          s += tmp[static_cast<std::size_t>(std::clamp(y + k, 0, h - 1) * w + x)];
        out[static_cast<std::size_t>(y * w + x)] = s / (2 * r + 1);
      }
    }
    return out;
  };
  const std::vector<double> fine = blur(a, 2);
  const std::vector<double> coarse = blur(a, 12);
  std::vector<double> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = 128.0 + 180.0 * fine[i] + 600.0 * coarse[i];
  return out;
}

// The camera view: the scene shifted by (dx, dy) (bilinear), 640x480.
void view(const std::vector<double>& scene, int sw, double dx, double dy,
          vpImage<unsigned char>& I) {
  I.resize(480, 640);
  for (unsigned int i = 0; i < 480; ++i) {
    for (unsigned int j = 0; j < 640; ++j) {
      const double x = j + 100.0 - dx;
      const double y = i + 100.0 - dy;
      const int x0 = static_cast<int>(std::floor(x));
      const int y0 = static_cast<int>(std::floor(y));
      const double fx = x - x0;
      const double fy = y - y0;
      auto at = [&](int xx, int yy) { return scene[static_cast<std::size_t>(yy * sw + xx)]; };
      const double v = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                       fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
      I[i][j] = static_cast<unsigned char>(std::clamp(v, 0.0, 255.0));
    }
  }
}

}  // namespace

int main() {
  const int sw = 840;
  const int sh = 680;
  const std::vector<double> scene = terrain(sw, sh, 7);

  vpImage<unsigned char> I;
  view(scene, sw, 0.0, 0.0, I);

  vsrSignCorrelationTracker tracker;  // default options; TrackerOptions::paper() for the 1997 one
  tracker.setCameraParameters(vpCameraParameters(800.0, 800.0, 320.0, 240.0));
  const vpImagePoint designated(240.0, 320.0);  // (row, column): what the operator clicked
  try {
    tracker.initTracking(I, designated);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "designation refused: %s\n", e.what());
    return 1;
  }

  double error = 0.0;
  for (int k = 1; k <= 30; ++k) {
    const double dx = 2.3 * k;  // the scene drifts right and up (pan and tilt)
    const double dy = -1.1 * k;
    view(scene, sw, dx, dy, I);
    try {
      tracker.track(I);  // ViSP style: throws when the target is lost
    } catch (const vpTrackingException& e) {
      std::fprintf(stderr, "frame %d: %s\n", k, e.what());
      return 1;
    }
    const vpImagePoint cog = tracker.getCog();
    error = std::hypot(cog.get_j() - (320.0 + dx), cog.get_i() - (240.0 + dy));
    std::printf(
        "frame %2d  x %7.2f  y %7.2f  score %.3f  state %-8s  p = (%.4f, %.4f)  error %.2f px\n", k,
        cog.get_j(), cog.get_i(), tracker.getScore(),
        vsr::trackStateName(tracker.getState()).c_str(), tracker.p[0], tracker.p[1], error);
  }
  return error < 2.0 ? 0 : 1;
}
