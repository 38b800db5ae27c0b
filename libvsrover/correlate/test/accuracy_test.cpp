// SPDX-License-Identifier: GPL-2.0-or-later
// Accuracy of the sign correlator on real imagery (Debian-packaged textures), moved by known
// motions: sub-pixel shifts, and photometric changes the paper says the sign of the DoG ignores.
// OpenCV's normalised cross-correlation runs the same trials beside it; the table is printed
// and written to correlator_accuracy.md in the working directory.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include "vsrover/correlate/correlator.h"
#include "vsrover/signal/adapt_opencv.h"
#include "vsrover/signal/sign_front_end.h"
#include "vsrover_test/data.h"
#include "vsrover_test/warp.h"

namespace vsr {
namespace {

// Natural terrain textures, and a periodic one (a brick wall) on which any correlator can lock
// onto the wrong period or a neighbouring brick edge: the accuracy goals apply to the first; the
// second is reported beside them with a looser bound (NCC fares worse on it).
const char* const kTextures[] = {"gravel.png", "grass.png", "moon.png", "brick.png"};
bool periodic(const std::string& name) {
  return name == "brick.png";
}

struct Stats {
  std::vector<double> errors;  // Euclidean error per trial, pixels of the searched image
  int refused = 0;             // trials at anchors refused as designations
  void add(double e) { errors.push_back(e); }
  [[nodiscard]] double mean() const {
    double s = 0;
    for (double e : errors) s += e;
    return errors.empty() ? 0 : s / static_cast<double>(errors.size());
  }
  [[nodiscard]] double fractionWithin(double limit) const {
    return errors.empty()
               ? 0
               : static_cast<double>(std::count_if(errors.begin(), errors.end(),
                                                   [&](double e) { return e <= limit; })) /
                     static_cast<double>(errors.size());
  }
  [[nodiscard]] double worst() const {
    return errors.empty() ? 0 : *std::max_element(errors.begin(), errors.end());
  }
};

// OpenCV NCC on the same 8-bit image the sign image was made from, with a parabola sub-pixel
// fit (the usual companion of matchTemplate). Returns the template centre found.
cv::Point2d nccFind(const cv::Mat& ref, cv::Point centre, const cv::Mat& img, cv::Size t) {
  const cv::Mat templ =
      ref(cv::Rect(centre.x - t.width / 2, centre.y - t.height / 2, t.width, t.height));
  cv::Mat r;
  cv::matchTemplate(img, templ, r, cv::TM_CCOEFF_NORMED);
  cv::Point best;
  cv::minMaxLoc(r, nullptr, nullptr, nullptr, &best);
  const auto fit = [](float l, float c, float h) {
    const double d = l - 2.0 * c + h;
    return d < 0 ? 0.5 * (l - h) / d : 0.0;
  };
  double dx = 0;
  double dy = 0;
  if (best.x > 0 && best.x + 1 < r.cols)
    dx = fit(r.at<float>(best.y, best.x - 1), r.at<float>(best), r.at<float>(best.y, best.x + 1));
  if (best.y > 0 && best.y + 1 < r.rows)
    dy = fit(r.at<float>(best.y - 1, best.x), r.at<float>(best), r.at<float>(best.y + 1, best.x));
  return {best.x + dx + t.width / 2, best.y + dy + t.height / 2};
}

struct Pipeline {
  FrontEndOptions options;
  Size templ{32, 32};
};

// One trial: cut at `anchor` (sign-image pixels) of `ref`, find it in `moved`, compare with the
// true position of that anchor under `m`. Errors in sign-image pixels.
struct TrialResult {
  bool designatable = true;  // false: refused as an operator designation (see below)
  double signError = 0;
  double nccError = 0;
};

// The designation rule of a rover operator's console: the patch must be textured and must not
// look like another place of its own image (second-peak ratio of its self-search <= 0.9, e.g.
// not a patch of a periodic brick wall). Trials at refused anchors are counted, not measured.
bool designatable(const SignTemplate& t, const SignImage& own) {
  if (!assessTexture(t.texture()).textured) return false;
  Correlator c;
  return c.search(t, own).ratio() <= 0.9;
}

TrialResult runTrial(const cv::Mat& ref, const test::Motion& m, const Pipeline& p, Point2d anchorPx,
                     SubpixelMethod method, bool withNcc) {
  SignFrontEnd fe(p.options);
  const cv::Mat moved = test::warp(ref, m);
  const SignImage a = fe.process(view(ref));
  const cv::Mat refSmall = p.options.subsample ? test::asMat(fe.subsampled()).clone() : ref;
  const SignImage b = fe.process(view(moved));
  const cv::Mat movedSmall = p.options.subsample ? test::asMat(fe.subsampled()).clone() : moved;
  const int ax = static_cast<int>(anchorPx.x);
  const int ay = static_cast<int>(anchorPx.y);
  const SignTemplate t = SignTemplate::cut(a, ax, ay, p.templ);
  TrialResult r;
  if (!designatable(t, a)) {
    r.designatable = false;
    return r;
  }
  // True position of the anchor: map its camera-pixel position through the motion.
  const Point2d src = a.toSource(Point2d{static_cast<double>(ax), static_cast<double>(ay)});
  const cv::Point2d dst = test::apply(m, {src.x, src.y});
  const Point2d truth = b.fromSource(Point2d{dst.x, dst.y});
  SearchOptions o;
  o.subpixel = method;
  o.window = Rect{ax - 12, ay - 12, 25, 25};
  Correlator c;
  const Match match = c.search(t, b, o);
  r.signError = std::hypot(match.position.x - truth.x, match.position.y - truth.y);
  if (withNcc) {
    const cv::Point2d n = nccFind(refSmall, {ax, ay}, movedSmall, {p.templ.width, p.templ.height});
    r.nccError = std::hypot(n.x - truth.x, n.y - truth.y);
  }
  return r;
}

std::vector<cv::Mat> loadTextures() {
  std::vector<cv::Mat> out;
  for (const char* name : kTextures) out.push_back(test::loadGrayMat(test::dataFile(name)));
  return out;
}

// Template anchors on a grid well inside the image.
std::vector<Point2d> anchors(Size signSize, int margin, int step) {
  std::vector<Point2d> out;
  for (int y = margin; y <= signSize.height - margin; y += step) {
    for (int x = margin; x <= signSize.width - margin; x += step) {
      out.push_back(Point2d{static_cast<double>(x), static_cast<double>(y)});
    }
  }
  return out;
}

std::string markdownTable(const std::map<std::string, std::pair<Stats, Stats>>& rows,
                          double limit) {
  std::ostringstream os;
  os << "| condition | trials | refused | sign: mean err | sign: within " << limit
     << " px | NCC: mean err | NCC: within " << limit << " px |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [name, s] : rows) {
    char sign[96];
    std::snprintf(sign, sizeof sign, "%.3f | %.1f%%", s.first.mean(),
                  100 * s.first.fractionWithin(limit));
    char ncc[96] = "- | -";  // NCC runs beside the default sub-pixel method only
    if (!s.second.errors.empty()) {
      std::snprintf(ncc, sizeof ncc, "%.3f | %.1f%%", s.second.mean(),
                    100 * s.second.fractionWithin(limit));
    }
    os << "| " << name << " | " << s.first.errors.size() << " | " << s.first.refused << " | "
       << sign << " | " << ncc << " |\n";
  }
  return os.str();
}

void appendReport(const std::string& title, const std::string& table) {
  std::ofstream f("correlator_accuracy.md", std::ios::app);
  f << "### " << title << "\n\n" << table << "\n";
  std::cout << title << "\n" << table << std::endl;
}

// Sub-pixel shifts at full resolution (no subsampling) and at the paper's 4x4 subsampling:
// mean error <= 0.25 px, and <= 0.5 px in >= 99% of trials.
TEST(CorrelatorAccuracy, SubpixelShiftsOnRealTextures) {
  const std::vector<cv::Mat> textures = loadTextures();
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> shift(-2.0, 2.0);
  std::map<std::string, std::pair<Stats, Stats>> rows;
  std::map<std::string, Stats> natural;
  for (const bool subsampled : {false, true}) {
    Pipeline p;
    p.options.subsample = subsampled ? std::optional<Size>(Size{128, 128}) : std::nullopt;
    const double scale = subsampled ? 4.0 : 1.0;  // 512 -> 128
    const Size signSize = subsampled ? Size{128, 128} : Size{512, 512};
    const std::vector<Point2d> grid = anchors(signSize, subsampled ? 24 : 48, subsampled ? 20 : 69);
    for (std::size_t t = 0; t < textures.size(); ++t) {
      for (const Point2d& a : grid) {
        for (int k = 0; k < 3; ++k) {
          test::Motion m;
          m.dx = shift(rng) * scale;
          m.dy = shift(rng) * scale;
          for (SubpixelMethod method : {SubpixelMethod::kEquiangular, SubpixelMethod::kParabola}) {
            const bool ncc = method == SubpixelMethod::kEquiangular;
            const TrialResult r = runTrial(textures[t], m, p, a, method, ncc);
            const std::string key =
                std::string(subsampled ? "128x128 (4x4 area)" : "full 512x512") + ", " +
                subpixelMethodName(method) + ", " + kTextures[t];
            if (!r.designatable) {
              ++rows[key].first.refused;
              continue;
            }
            rows[key].first.add(r.signError);
            if (ncc) rows[key].second.add(r.nccError);
            if (!periodic(kTextures[t])) {
              const std::string pooled = std::string(subsampled ? "128x128" : "full 512x512") +
                                         ", " + subpixelMethodName(method) + ", natural textures";
              natural[pooled].add(r.signError);
            }
          }
        }
      }
    }
  }
  appendReport("Sub-pixel shifts (error in pixels of the searched image)",
               markdownTable(rows, 0.5));
  const std::string method = subpixelMethodName(SearchOptions{}.subpixel);
  int pooledRows = 0;
  for (const auto& [name, st] : natural) {
    std::cout << name << ": " << st.errors.size() << " trials, mean " << st.mean()
              << ", within 0.5 px " << 100 * st.fractionWithin(0.5) << "%\n";
    if (name.find(method) == std::string::npos) continue;
    ++pooledRows;
    EXPECT_GE(st.errors.size(), 150U) << name;
    EXPECT_LE(st.mean(), 0.25) << name;
    EXPECT_GE(st.fractionWithin(0.5), 0.99) << name << " worst " << st.worst();
  }
  EXPECT_EQ(pooledRows, 2);
  for (const auto& [name, st] : rows) {
    if (name.find("brick") != std::string::npos && name.find(method) != std::string::npos) {
      EXPECT_GE(st.first.fractionWithin(1.0), 0.9) << name;
    }
    if (name.find("gravel") != std::string::npos || name.find("grass") != std::string::npos) {
      EXPECT_LE(st.first.refused * 5, static_cast<int>(st.first.errors.size())) << name;
    }
  }
}

// Photometric changes at the paper's settings (128x120-class subsampling, DoG 10/14): the peak
// stays within 1 px.
TEST(CorrelatorAccuracy, PeakStableUnderGainOffsetNoiseAndJpeg) {
  const std::vector<cv::Mat> textures = loadTextures();
  Pipeline p;
  p.options.subsample = Size{128, 128};
  const std::vector<Point2d> grid = anchors(Size{128, 128}, 24, 20);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> shift(-1.5, 1.5);
  struct Condition {
    std::string name;
    double gain;
    double offset;
    double noise;
    int jpeg;
  };
  const std::vector<Condition> conditions = {
      {"gain 0.5", 0.5, 0, 0, 0},       {"gain 2.0", 2.0, -120, 0, 0},
      {"offset +50", 1, 50, 0, 0},      {"offset -50", 1, -50, 0, 0},
      {"noise sigma 5", 1, 0, 5, 0},    {"noise sigma 10", 1, 0, 10, 0},
      {"JPEG quality 30", 1, 0, 0, 30}, {"gain 0.7 + noise 10 + JPEG 30", 0.7, 20, 10, 30},
  };
  std::map<std::string, std::pair<Stats, Stats>> rows;
  std::map<std::string, Stats> natural;
  std::uint64_t seed = 1;
  for (const Condition& c : conditions) {
    for (std::size_t ti = 0; ti < textures.size(); ++ti) {
      const cv::Mat& tex = textures[ti];
      for (const Point2d& a : grid) {
        test::Motion m;
        m.dx = shift(rng) * 4.0;
        m.dy = shift(rng) * 4.0;
        m.gain = c.gain;
        m.offset = c.offset;
        m.noiseSigma = c.noise;
        m.jpegQuality = c.jpeg;
        m.seed = seed++;
        const TrialResult r = runTrial(tex, m, p, a, SearchOptions{}.subpixel, true);
        const std::string key = c.name + (periodic(kTextures[ti]) ? ", brick.png" : ", natural");
        if (!r.designatable) {
          ++rows[key].first.refused;
          continue;
        }
        rows[key].first.add(r.signError);
        rows[key].second.add(r.nccError);
      }
    }
  }
  appendReport("Photometric changes, 512x512 -> 128x128, DoG 10/14 (error in sign-image pixels)",
               markdownTable(rows, 1.0));
  for (const auto& [name, st] : rows) {
    if (name.find("brick") != std::string::npos) {
      EXPECT_GE(st.first.fractionWithin(1.0), 0.9) << name << " worst " << st.first.worst();
    } else {
      EXPECT_GE(st.first.fractionWithin(1.0), 0.99) << name << " worst " << st.first.worst();
    }
  }
}

}  // namespace
}  // namespace vsr
