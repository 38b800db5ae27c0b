// SPDX-License-Identifier: GPL-2.0-or-later
#include "pose_refinement.h"

#include <algorithm>
#include <cmath>

namespace vsr::detail {
namespace {

// Score margins (fractions of the template's bits) by which a pose probe must beat the current
// pose in the refinement on a mild decay. A roll probe needs more: roll changes few bits of a
// template of a smooth or blob-like feature, and 4 bits in 1000 let noise walk the roll estimate
// by degrees (vsr-track-eval, goal sets over seeds 1-8: 95.0 % with 16 in 1000, 93.5 % with 4).
constexpr double kScaleProbeNoise = 0.004;
constexpr double kRollProbeNoise = 0.016;

// Vertex of the parabola through (-1, a), (0, b), (1, c), clamped to [-1, 1].
double parabolaVertex(double a, double b, double c) {
  const double d = a - 2.0 * b + c;
  if (d >= 0.0) return 0.0;
  return std::clamp(0.5 * (a - c) / d, -1.0, 1.0);
}

// The move (in probe steps, at most half of one) of a mild-decay probe pair lo, hi around mid:
// a probe must beat the current pose by `noise` (more than the scores' noise), and a flat
// triple is no evidence.
double probeMove(double lo, double mid, double hi, double noise) {
  if (lo > mid + noise && lo >= hi) return -0.5;
  if (hi > mid + noise) return 0.5;
  if (lo - 2.0 * mid + hi > -noise) return 0.0;
  return std::clamp(parabolaVertex(lo, mid, hi), -0.5, 0.5);
}

}  // namespace

Sighting PoseRefiner::bankSearch(Point2d c, int radius, double& s, double& r,
                                 const Sighting& current, PoseFreedom freedom) {
  const bool doRoll = freedom.roll && options_.roll.rangeDeg > 0.0;
  const bool doScale = freedom.scale;
  Sighting best = current;
  double bestS = s;
  double bestR = r;
  auto tryPose = [&](double ts, double tr) {
    const SignTemplate t = levels_.build(levels_.coarse, ts, tr);
    return search_.coarse(t, c, radius);
  };
  if (doRoll) {
    const double step = options_.roll.stepDeg;
    const int n = static_cast<int>(std::floor(options_.roll.rangeDeg / step + 1e-9));
    for (int k = -n; k <= n; ++k) {
      if (k == 0) continue;
      const Sighting t = tryPose(s, r + k * step);
      if (t.score > best.score) {
        best = t;
        bestR = r + k * step;
      }
    }
    // Refine by half a step on each side and a parabola.
    const double h = 0.5 * step;
    const Sighting lo = tryPose(s, bestR - h);
    const Sighting hi = tryPose(s, bestR + h);
    const double v = parabolaVertex(lo.score, best.score, hi.score);
    if (lo.score > best.score) {
      best = lo;
      bestR -= h;
    } else if (hi.score > best.score) {
      best = hi;
      bestR += h;
    } else if (std::abs(v) > 0.05) {
      const double rr = bestR + v * h;
      const Sighting t = tryPose(s, rr);
      if (t.score >= best.score) {
        best = t;
        bestR = rr;
      }
    }
  }
  if (doScale) {
    const double st = options_.scale.step;
    const Sighting lo = tryPose(bestS / st, bestR);
    const Sighting hi = tryPose(bestS * st, bestR);
    const double v = parabolaVertex(lo.score, best.score, hi.score);
    if (lo.score > best.score || hi.score > best.score) {
      const bool up = hi.score > lo.score;
      best = up ? hi : lo;
      bestS = up ? bestS * st : bestS / st;
    } else if (std::abs(v) > 0.05) {
      const double ss = bestS * std::pow(st, v);
      const Sighting t = tryPose(ss, bestR);
      if (t.score >= best.score) {
        best = t;
        bestS = ss;
      }
    }
  }
  s = std::clamp(bestS, options_.scale.minScale, options_.scale.maxScale);
  r = bestR;
  return best;
}

std::optional<double> PoseRefiner::refineOnMildDecay(Sighting& c, double& s, double& r,
                                                     PoseFreedom freedom) {
  Level& coarse = levels_.coarse;
  double ns = s;
  double nr = r;
  if (freedom.scale) {
    const double st = std::sqrt(options_.scale.step);
    const Sighting lo = search_.coarse(levels_.build(coarse, s / st, r), c.pos, 1);
    const Sighting hi = search_.coarse(levels_.build(coarse, s * st, r), c.pos, 1);
    const double v = probeMove(lo.score, c.score, hi.score, kScaleProbeNoise);
    if (std::abs(v) > 0.05) ns = s * std::pow(st, v);
  }
  if (freedom.roll && options_.roll.rangeDeg > 0.0) {
    const double h = 0.5 * options_.roll.stepDeg;
    const Sighting lo = search_.coarse(levels_.build(coarse, s, r - h), c.pos, 1);
    const Sighting hi = search_.coarse(levels_.build(coarse, s, r + h), c.pos, 1);
    const double v = probeMove(lo.score, c.score, hi.score, kRollProbeNoise);
    if (std::abs(v) > 0.05) nr = r + v * h;
  }
  if (ns == s && nr == r) return std::nullopt;
  levels_.ensureTemplate(coarse, std::clamp(ns, options_.scale.minScale, options_.scale.maxScale),
                         nr);
  const Sighting again = search_.coarse(coarse.templ, c.pos, 2);
  if (search_.acceptNormal(again) && again.score >= c.score) {
    c = again;
    s = coarse.builtScale;
    r = coarse.builtRoll;
    return ns;
  }
  levels_.ensureTemplate(coarse, s, r);
  return std::nullopt;
}

Sighting PoseRefiner::refineAnchorPose(Point2d c, int rad, double& s, double& r, bool thoroughRoll,
                                       PoseFreedom freedom) {
  Level& coarse = levels_.coarse;
  Sighting a0 = search_.coarse(levels_.anchorTemplate(coarse, s, r), c, rad);
  if (!a0.searched) return a0;
  bool moved = false;
  if (freedom.scale) {
    const double st = std::sqrt(options_.scale.step);
    const Sighting lo = search_.coarse(levels_.buildAnchor(coarse, s / st, r), c, rad);
    const Sighting hi = search_.coarse(levels_.buildAnchor(coarse, s * st, r), c, rad);
    // A refinement, not a search (the bank searches): half steps, at most one of them.
    const double v = std::clamp(parabolaVertex(lo.score, a0.score, hi.score), -1.0, 1.0);
    s = std::clamp(s * std::pow(st, v), options_.scale.minScale, options_.scale.maxScale);
    moved = moved || std::abs(v) > 0.02;
  }
  // Roll is found by the bank search (when the score decays); here it is only refined, and
  // only when there is some (saves two template builds per refresh on level ground).
  // A roll the tracker only just noticed (the bank ran, or the roll moved since the last
  // template) is refined in up to three quarter-step moves against the designation.
  if (freedom.roll && std::abs(r) > 0.5) {
    const double h = 0.25 * options_.roll.stepDeg;
    const int passes = thoroughRoll ? 3 : 1;
    for (int pass = 0; pass < passes; ++pass) {
      const Sighting lo = search_.coarse(levels_.buildAnchor(coarse, s, r - h), c, rad);
      const Sighting hi = search_.coarse(levels_.buildAnchor(coarse, s, r + h), c, rad);
      const Sighting mid =
          moved ? search_.coarse(levels_.anchorTemplate(coarse, s, r), c, rad) : a0;
      double v = 0.0;
      if (lo.score > mid.score && lo.score >= hi.score) {
        v = -1.0;
      } else if (hi.score > mid.score) {
        v = 1.0;
      } else {
        v = parabolaVertex(lo.score, mid.score, hi.score);
      }
      r += v * h;
      moved = moved || std::abs(v) > 0.02;
      if (std::abs(v) < 0.5) break;
    }
  }
  return moved ? search_.coarse(levels_.anchorTemplate(coarse, s, r), c, rad) : a0;
}

}  // namespace vsr::detail
