// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/roll.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/signal/sign_front_end.h"

namespace vsr {
namespace {

// Largest template (<= wanted, even sides) that fits around the target in the working image.
Size fittingTemplate(Size wanted, Size working, Point2d anchor) {
  const auto side = [](int want, int size, double a) {
    const int ai = static_cast<int>(std::lround(a));
    const int room =
        2 * std::min(ai, size - 1 - ai);  // anchor at w/2: need w/2 <= ai, w - w/2 <= size - ai
    int s = std::min(want, room);
    if (s % 2 != 0) --s;
    return s;
  };
  return Size{side(wanted.width, working.width, anchor.x),
              side(wanted.height, working.height, anchor.y)};
}

}  // namespace

void RollOptions::validate() const {
  const auto bad = [](const std::string& m) { throw InvalidArgument("roll options: " + m); };
  if (!std::isfinite(fixedDeg) || std::abs(fixedDeg) > 45.0)
    bad("fixedDeg " + formatNumber(fixedDeg, 4) + " must be in [-45, 45]");
  if (!std::isfinite(rangeDeg) || rangeDeg <= 0.0 || rangeDeg > 20.0)
    bad("rangeDeg " + formatNumber(rangeDeg, 4) + " must be in (0, 20]");
  if (!std::isfinite(stepDeg) || stepDeg <= 0.0 || stepDeg > rangeDeg)
    bad("stepDeg " + formatNumber(stepDeg, 4) + " must be in (0, rangeDeg]");
  if (!std::isfinite(fitWindowDeg) || fitWindowDeg < stepDeg)
    bad("fitWindowDeg " + formatNumber(fitWindowDeg, 4) + " must be >= stepDeg");
  if (templateSize.width < SignTemplate::kMinSide || templateSize.height < SignTemplate::kMinSide ||
      templateSize.width > SignTemplate::kMaxSide || templateSize.height > SignTemplate::kMaxSide) {
    bad("templateSize " + toString(templateSize) + " is outside 4..512 per side");
  }
}

std::string RollEstimate::briefReport() const {
  if (!estimated) return "roll " + formatNumber(deg, 4) + " deg (not estimated: " + note + ")";
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "roll %+.3f deg from %zu distant target(s) (mean score %.4f, %.4f at 0 deg)", deg,
                targets.size(), bestScore, zeroScore);
  return buf;
}

RollEstimate estimateRoll(const std::vector<DistantView>& views, const RangeCorrelatorOptions& base,
                          const RollOptions& options) {
  options.validate();
  base.validate();
  if (views.empty()) throw InvalidArgument("roll estimation needs at least one distant target");

  // One correlator per view with a template that fits there; the left side is processed once.
  struct Job {
    RangeCorrelatorOptions o;
    Point2d pixel;
  };
  std::vector<Job> jobs;
  RollEstimate est;
  est.estimated = true;
  for (const DistantView& v : views) {
    if (v.left.empty() || v.right.empty())
      throw InvalidArgument("roll: empty image for '" + v.name + "'");
    const Size source = v.left.size();
    RangeCorrelatorOptions o = base;
    if (options.fullResolution) o.frontEnd.subsample = std::nullopt;
    o.frontEnd.validateFor(source);
    const Size working = o.frontEnd.subsample.value_or(source);
    const Point2d anchor{(v.pixel.x + 0.5) * working.width / source.width - 0.5,
                         (v.pixel.y + 0.5) * working.height / source.height - 0.5};
    Job j{o, v.pixel};
    j.o.templateSize = fittingTemplate(options.templateSize, working, anchor);
    if (j.o.templateSize.width < SignTemplate::kMinSide ||
        j.o.templateSize.height < SignTemplate::kMinSide) {
      throw SizeError("roll: distant target '" + v.name + "' at (" + formatNumber(v.pixel.x, 4) +
                      ", " + formatNumber(v.pixel.y, 4) +
                      ") is too close to the image border for a template");
    }
    j.o.requireTexture = false;
    jobs.push_back(j);
    est.targets.push_back(v.name);
  }

  std::map<double, double> scores;  // angle -> mean normalised score
  const auto scoreAt = [&](double deg) {
    const double key = std::round(deg * 1e6) / 1e6;
    if (auto it = scores.find(key); it != scores.end()) return it->second;
    double sum = 0.0;
    for (std::size_t i = 0; i < views.size(); ++i) {
      RangeCorrelatorOptions o = jobs[i].o;
      o.rollDeg = key;
      RangeCorrelator rc(o);
      const DisparityMeasurement m = rc.measure(views[i].left, views[i].right, jobs[i].pixel);
      if (std::isnan(m.disparity)) {
        throw SizeError("roll: cannot correlate distant target '" + views[i].name +
                        "': " + m.reason);
      }
      sum += m.score;
    }
    const double mean = sum / static_cast<double>(views.size());
    scores[key] = mean;
    return mean;
  };

  const int steps = static_cast<int>(std::floor(options.rangeDeg / options.stepDeg + 1e-9));
  double best = 0.0;
  double bestScore = -1.0;
  for (int i = -steps; i <= steps; ++i) {
    const double deg = i * options.stepDeg;
    const double s = scoreAt(deg);
    if (s > bestScore || (s == bestScore && std::abs(deg) < std::abs(best))) {
      bestScore = s;
      best = deg;
    }
  }
  // Least-squares parabola s = c0 + c1 u + c2 u^2 (u = deg - best) through the window.
  double m[3][4] = {};
  for (const auto& [deg, s] : scores) {
    const double u = deg - best;
    if (std::abs(u) > options.fitWindowDeg + 1e-9) continue;
    const double p[3] = {1.0, u, u * u};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += p[r] * p[c];
      m[r][3] += p[r] * s;
    }
  }
  for (int c = 0; c < 3; ++c) {  // Gauss-Jordan with partial pivoting on the 3x3 system
    int piv = c;
    for (int r = c + 1; r < 3; ++r) {
      if (std::abs(m[r][c]) > std::abs(m[piv][c])) piv = r;
    }
    for (int k = 0; k < 4; ++k) std::swap(m[c][k], m[piv][k]);
    if (std::abs(m[c][c]) < 1e-300) break;
    for (int r = 0; r < 3; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (int k = 0; k < 4; ++k) m[r][k] -= f * m[c][k];
    }
  }
  double refined = best;
  if (std::abs(m[1][1]) > 1e-300 && std::abs(m[2][2]) > 1e-300) {
    const double c1 = m[1][3] / m[1][1];
    const double c2 = m[2][3] / m[2][2];
    if (c2 < 0.0)
      refined = best + std::clamp(-c1 / (2.0 * c2), -options.fitWindowDeg, options.fitWindowDeg);
  }
  est.deg = refined;
  est.bestScore = bestScore;
  est.zeroScore = scoreAt(0.0);
  for (const auto& [deg, s] : scores) est.curve.push_back(RollSample{deg, s});
  return est;
}

}  // namespace vsr
