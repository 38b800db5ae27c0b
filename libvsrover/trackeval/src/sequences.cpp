// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/trackeval/sequences.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "vsrover/core/data_path.h"
#include "vsrover/core/error.h"
#include "vsrover/imageio/image_file.h"

namespace vsr::trackeval {
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr const char* kSkimage = "usr/lib/python3/dist-packages/skimage/data";

// Non-repeating terrain: 256x256 crops of the texture at random places, turned by multiples of
// 90 deg and flipped at random, laid on a 224-pixel grid and cross-faded over their 32-pixel
// overlaps.
cv::Mat bombedTerrain(const cv::Mat& t, int width, int height, std::mt19937_64& rng) {
  constexpr int kPatch = 256;
  constexpr int kPitch = 224;
  constexpr int kFade = kPatch - kPitch;
  std::uniform_int_distribution<int> pos(0, std::min(t.cols, t.rows) - kPatch);
  std::uniform_int_distribution<int> turn(0, 3);
  std::uniform_int_distribution<int> flip(0, 1);
  cv::Mat sum = cv::Mat::zeros(height + kPatch, width + kPatch, CV_32F);
  cv::Mat weight = cv::Mat::zeros(sum.size(), CV_32F);
  cv::Mat ramp(kPatch, kPatch, CV_32F);
  for (int y = 0; y < kPatch; ++y) {
    for (int x = 0; x < kPatch; ++x) {
      const auto edge = [&](int v) {
        return std::min({1.0f, (static_cast<float>(v) + 0.5f) / kFade,
                         (static_cast<float>(kPatch - v) - 0.5f) / kFade});
      };
      ramp.at<float>(y, x) = edge(x) * edge(y);
    }
  }
  for (int y0 = 0; y0 < height; y0 += kPitch) {
    for (int x0 = 0; x0 < width; x0 += kPitch) {
      cv::Mat patch = t(cv::Rect(pos(rng), pos(rng), kPatch, kPatch)).clone();
      const int k = turn(rng);
      if (k == 1) cv::rotate(patch, patch, cv::ROTATE_90_CLOCKWISE);
      if (k == 2) cv::rotate(patch, patch, cv::ROTATE_180);
      if (k == 3) cv::rotate(patch, patch, cv::ROTATE_90_COUNTERCLOCKWISE);
      if (flip(rng) == 1) cv::flip(patch, patch, 1);
      cv::Mat f;
      patch.convertTo(f, CV_32F);
      const cv::Rect r(x0, y0, kPatch, kPatch);
      sum(r) += f.mul(ramp);
      weight(r) += ramp;
    }
  }
  cv::Mat out;
  cv::divide(sum, cv::max(weight, 1e-3), out);
  cv::Mat world;
  out(cv::Rect(kFade, kFade, width, height)).convertTo(world, CV_8U);
  return world;
}

// The most textured of a few random crops (high-pass energy): operators designate features with
// texture (the tracker refuses the others).
cv::Rect texturedCrop(const cv::Mat& t, int side, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> px(0, t.cols - side);
  std::uniform_int_distribution<int> py(0, t.rows - side);
  cv::Rect best;
  double bestEnergy = -1.0;
  for (int i = 0; i < 6; ++i) {
    const cv::Rect r(px(rng), py(rng), side, side);
    cv::Mat f;
    t(r).convertTo(f, CV_32F);
    cv::Mat low;
    cv::GaussianBlur(f, low, cv::Size(0, 0), 4.0);
    cv::Scalar mean;
    cv::Scalar dev;
    cv::meanStdDev(f - low, mean, dev);
    if (dev[0] > bestEnergy) {
      bestEnergy = dev[0];
      best = r;
    }
  }
  return best;
}

struct World {
  cv::Mat image;      // CV_8UC1
  cv::Point2d point;  // the designated world point
};

World makeWorld(const SequenceSpec& spec, const TextureLibrary& lib, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  World w;
  w.image = bombedTerrain(lib.get(spec.background), 2560, 2560, rng);
  const cv::Point2d centre(w.image.cols / 2.0 + uni(-200, 200),
                           w.image.rows / 2.0 + uni(-200, 200));

  // The feature: a 200x200 crop of another texture with more contrast and a shifted mean, inside
  // an irregular soft outline ("a rock").
  const cv::Mat& ft = lib.get(spec.feature);
  const int side = 200;
  cv::Mat patch;
  ft(texturedCrop(ft, side, rng)).convertTo(patch, CV_32F);
  const cv::Scalar mean = cv::mean(patch);
  const double contrast = uni(1.0, 1.4);
  const double shift = uni(-25, 25);
  patch = (patch - mean[0]) * contrast + mean[0] + shift;
  const double a1 = uni(0, 6.28);
  const double a2 = uni(0, 6.28);
  const double a3 = uni(0, 6.28);
  const double r0 = uni(70, 90);
  const int x0 = static_cast<int>(std::lround(centre.x)) - side / 2;
  const int y0 = static_cast<int>(std::lround(centre.y)) - side / 2;
  for (int y = 0; y < side; ++y) {
    auto* dst = w.image.ptr<std::uint8_t>(y0 + y) + x0;
    const float* src = patch.ptr<float>(y);
    for (int x = 0; x < side; ++x) {
      const double dx = x - side / 2.0 + 0.5;
      const double dy = y - side / 2.0 + 0.5;
      const double phi = std::atan2(dy, dx);
      const double radius = r0 * (1.0 + 0.12 * std::sin(2 * phi + a1) +
                                  0.08 * std::sin(3 * phi + a2) + 0.05 * std::sin(5 * phi + a3));
      const double alpha = std::clamp((radius - std::hypot(dx, dy)) / 6.0 + 0.5, 0.0, 1.0);
      const double v = alpha * src[x] + (1.0 - alpha) * dst[x];
      dst[x] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  w.point = cv::Point2d(centre.x + uni(-15, 15), centre.y + uni(-15, 15));
  return w;
}

// Content transform of a roll about the image centre: counter-clockwise on screen for positive
// angles (y points down).
cv::Matx22d rollMatrix(double deg) {
  const double a = deg * std::numbers::pi / 180.0;
  return cv::Matx22d(std::cos(a), std::sin(a), -std::sin(a), std::cos(a));
}

std::vector<double> rollProfile(const SequenceSpec& spec, std::mt19937_64& rng) {
  std::vector<double> roll(static_cast<std::size_t>(spec.frames), 0.0);
  std::normal_distribution<double> sway(0.0, 0.15);
  for (double& r : roll) r = sway(rng);
  if (spec.rollMaxDeg <= 0.0 || spec.rollJolts <= 0) return roll;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  // Jolts start at evenly spread, jittered frames, hold 3-8 frames, and return over 2.
  const int n = spec.rollJolts;
  const double span = static_cast<double>(spec.frames - 12) / n;
  for (int j = 0; j < n; ++j) {
    const int start = 5 + static_cast<int>(j * span + u01(rng) * std::max(1.0, span - 12.0));
    const int hold = 3 + static_cast<int>(u01(rng) * 6.0);
    const double amp = (u01(rng) < 0.5 ? -1.0 : 1.0) *
                       (spec.rollMinDeg + (spec.rollMaxDeg - spec.rollMinDeg) * u01(rng));
    for (int k = start; k < std::min(spec.frames, start + hold + 2); ++k) {
      const int into = k - start;
      const double f = into < hold ? 1.0 : (into == hold ? 0.5 : 0.0);
      roll[static_cast<std::size_t>(k)] += amp * f;
    }
  }
  return roll;
}

}  // namespace

TextureLibrary::TextureLibrary(const fs::path& dataDir) {
  // The standard data path (the Debian packages' folders among them); a folder the caller names
  // comes first, as the skimage folder itself or as a root it was unpacked into.
  DataPath path = DataPath::standard();
  if (!dataDir.empty()) {
    path.prepend(dataDir);
    path.prepend(dataDir / kSkimage);
  }
  folder_ = path.find("gravel.png").parent_path();
  for (const auto& n : names()) {
    textures_[n] = imageio::readGrayMat(folder_ / (n + ".png"));
  }
}

const cv::Mat& TextureLibrary::get(const std::string& name) const {
  const auto it = textures_.find(name);
  if (it == textures_.end()) throw InvalidArgument("unknown texture '" + name + "'");
  return it->second;
}

std::vector<std::string> TextureLibrary::names() {
  return {"gravel", "grass", "moon", "brick"};
}

Sequence render(const SequenceSpec& spec, const TextureLibrary& textures) {
  if (spec.frames < 2) throw InvalidArgument("sequence '" + spec.name + "': fewer than 2 frames");
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  const World world = makeWorld(spec, textures, rng);
  const std::vector<double> roll = rollProfile(spec, rng);

  Sequence seq;
  seq.spec = spec;
  const cv::Point2d centre((kWidth - 1) / 2.0, (kHeight - 1) / 2.0);
  cv::Point2d p(centre.x + uni(-60, 60), centre.y + uni(-40, 40));
  const double a0 = uni(0, 2 * std::numbers::pi);
  const double v0 = uni(0.3, 1.0) * spec.panSpeed;
  cv::Point2d v(v0 * std::cos(a0), v0 * std::sin(a0));
  double gain = 1.0;
  double offset = 0.0;
  double blur = spec.blurMaxSigma > 0.0 ? uni(0.0, spec.blurMaxSigma) : 0.0;
  int nextBlurChange = 5 + static_cast<int>(uni(0, 10));
  std::vector<int> steps;
  if (spec.photometric) {
    steps = {8 + static_cast<int>(uni(0, spec.frames / 2.0)),
             spec.frames / 2 + static_cast<int>(uni(0, spec.frames / 2.0 - 4))};
  }
  const double lo = 150;
  const double hi = kWidth - 150;
  const double top = 120;
  const double bottom = kHeight - 120;
  for (int k = 0; k < spec.frames; ++k) {
    const double t = static_cast<double>(k) / (spec.frames - 1);
    const double s = spec.scaleStart * std::pow(spec.scaleEnd / spec.scaleStart, t);
    const double r = roll[static_cast<std::size_t>(k)];
    if (k > 0) {
      v.x += 0.25 * spec.panSpeed * n01(rng);
      v.y += 0.25 * spec.panSpeed * n01(rng);
      const double speed = std::hypot(v.x, v.y);
      if (speed > spec.panSpeed) v *= spec.panSpeed / speed;
      p += v;
      if (p.x < lo || p.x > hi) {
        v.x = -v.x;
        p.x = std::clamp(p.x, lo, hi);
      }
      if (p.y < top || p.y > bottom) {
        v.y = -v.y;
        p.y = std::clamp(p.y, top, bottom);
      }
    }
    const cv::Matx22d R = rollMatrix(r);
    const cv::Vec2d pc = R * cv::Vec2d(p.x - centre.x, p.y - centre.y);
    const cv::Point2d c(centre.x + pc[0], centre.y + pc[1]);
    const cv::Matx22d A = R * s;
    const cv::Matx22d Ai = A.inv();

    // The world region the frame sees.
    double wx0 = 1e18;
    double wy0 = 1e18;
    double wx1 = -1e18;
    double wy1 = -1e18;
    for (const cv::Point2d q : {cv::Point2d(0, 0), cv::Point2d(kWidth, 0), cv::Point2d(0, kHeight),
                                cv::Point2d(kWidth, kHeight)}) {
      const cv::Vec2d w = Ai * cv::Vec2d(q.x - c.x, q.y - c.y);
      wx0 = std::min(wx0, world.point.x + w[0]);
      wy0 = std::min(wy0, world.point.y + w[1]);
      wx1 = std::max(wx1, world.point.x + w[0]);
      wy1 = std::max(wy1, world.point.y + w[1]);
    }
    const cv::Rect roi = cv::Rect(cv::Point(static_cast<int>(wx0) - 8, static_cast<int>(wy0) - 8),
                                  cv::Point(static_cast<int>(wx1) + 9, static_cast<int>(wy1) + 9)) &
                         cv::Rect(0, 0, world.image.cols, world.image.rows);
    cv::Mat src = world.image(roi);
    cv::Mat smoothed;
    if (s < 0.95) {
      const double sigma = 0.45 * std::sqrt(1.0 / (s * s) - 1.0);
      cv::GaussianBlur(src, smoothed, cv::Size(0, 0), sigma);
      src = smoothed;
    }
    const cv::Vec2d o = A * cv::Vec2d(roi.x - world.point.x, roi.y - world.point.y);
    const cv::Matx23d M(A(0, 0), A(0, 1), o[0] + c.x, A(1, 0), A(1, 1), o[1] + c.y);
    cv::Mat view;
    cv::warpAffine(src, view, cv::Mat(M), cv::Size(kWidth, kHeight), cv::INTER_LINEAR,
                   cv::BORDER_REFLECT101);

    // Optics and sensor.
    if (spec.blurMaxSigma > 0.0 && k >= nextBlurChange) {
      blur = uni(0.0, spec.blurMaxSigma);
      nextBlurChange = k + 5 + static_cast<int>(uni(0, 10));
    }
    if (spec.photometric && k > 0) {
      gain = std::clamp(gain + 0.02 * n01(rng), 1.0 - spec.gainRange, 1.0 + spec.gainRange);
      offset = std::clamp(offset + 1.5 * n01(rng), -25.0, 25.0);
      if (std::find(steps.begin(), steps.end(), k) != steps.end()) {
        const double jump = uni(0.15, 0.25) * (gain > 1.0 ? -1.0 : 1.0);
        gain = std::clamp(gain + jump, 1.0 - spec.gainRange, 1.0 + spec.gainRange);
      }
    }
    cv::Mat f;
    view.convertTo(f, CV_32F);
    if (blur > 0.05) cv::GaussianBlur(f, f, cv::Size(0, 0), blur);
    f = f * gain + offset;
    if (spec.noiseSigma > 0.0) {
      cv::Mat noise(f.size(), CV_32F);
      cv::RNG cvRng(spec.seed * 1000003ULL + static_cast<std::uint64_t>(k));
      cvRng.fill(noise, cv::RNG::NORMAL, 0.0, spec.noiseSigma);
      f += noise;
    }
    Frame fr;
    f.convertTo(fr.image, CV_8U);
    fr.truth = c;
    fr.scale = s / spec.scaleStart;
    fr.rollDeg = r;
    seq.frames.push_back(std::move(fr));
  }
  return seq;
}

std::vector<std::string> standardSetNames() {
  return {"pan_tilt", "approach_4x", "roll_2_5", "roll_5_10", "photometric", "combined"};
}

std::vector<std::string> goalSetNames() {
  return {"roll_2_5", "combined"};
}

std::vector<SequenceSpec> standardSets(int perSet, int frames, std::uint64_t seed) {
  if (perSet < 1 || frames < 2) {
    throw InvalidArgument("standardSets: need at least 1 sequence per set and 2 frames, got " +
                          std::to_string(perSet) + " and " + std::to_string(frames));
  }
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"gravel", "moon"},  {"grass", "gravel"}, {"moon", "brick"},
      {"gravel", "grass"}, {"moon", "gravel"},  {"grass", "moon"}};
  std::vector<SequenceSpec> out;
  const auto sets = standardSetNames();
  for (std::size_t si = 0; si < sets.size(); ++si) {
    for (int i = 0; i < perSet; ++i) {
      SequenceSpec s;
      s.set = sets[si];
      char idx[16];
      std::snprintf(idx, sizeof idx, "%02d", i);
      s.name = s.set + "/" + idx;
      const auto& pr = pairs[static_cast<std::size_t>(i) % pairs.size()];
      s.background = pr.first;
      s.feature = pr.second;
      s.frames = frames;
      s.seed = seed * 7919ULL + si * 1000ULL + static_cast<std::uint64_t>(i) + 1;
      s.noiseSigma = 2.0;
      if (s.set == "pan_tilt") {
        s.scaleStart = s.scaleEnd = 0.8;
        s.panSpeed = 14.0;
      } else if (s.set == "approach_4x") {
        s.scaleStart = 0.5;
        s.scaleEnd = 2.0;
        s.panSpeed = 4.0;
      } else if (s.set == "roll_2_5" || s.set == "roll_5_10") {
        s.scaleStart = 0.5;
        s.scaleEnd = 2.0;
        s.panSpeed = 4.0;
        s.rollMinDeg = s.set == "roll_2_5" ? 2.0 : 5.0;
        s.rollMaxDeg = s.set == "roll_2_5" ? 5.0 : 10.0;
        s.rollJolts = 2;
      } else if (s.set == "photometric") {
        s.scaleStart = 0.6;
        s.scaleEnd = 1.2;
        s.panSpeed = 4.0;
        s.photometric = true;
        s.gainRange = 0.45;
        s.noiseSigma = 3.0 + 5.0 * ((i * 37) % 11) / 10.0;  // 3 .. 8
        s.blurMaxSigma = 1.5;
      } else {  // combined
        s.scaleStart = 0.5;
        s.scaleEnd = 2.0;
        s.panSpeed = 8.0;
        s.rollMinDeg = 2.0;
        s.rollMaxDeg = 5.0;
        s.rollJolts = 2;
        s.photometric = true;
        s.gainRange = 0.3;
        s.noiseSigma = 3.0 + 2.0 * ((i * 37) % 11) / 10.0;  // 3 .. 5
        s.blurMaxSigma = 1.0;
      }
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace vsr::trackeval
