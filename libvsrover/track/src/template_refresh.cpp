// SPDX-License-Identifier: GPL-2.0-or-later
#include "template_refresh.h"

#include <cmath>

#include "vsrover/correlate/texture.h"

namespace vsr::detail {
namespace {

// Foveal sign pixels within which two position estimates (tracked, coarse anchor, foveal
// anchor) agree: about the foveal peak's spread on the sequences of vsr-track-eval.
constexpr double kAnchorAgreement = 1.5;

Point2d towards(Point2d from, Point2d to, double weight) {
  return Point2d{from.x + weight * (to.x - from.x), from.y + weight * (to.y - from.y)};
}

}  // namespace

std::optional<Refreshed> TemplateRefresh::refresh(const GrayView& img, const RefreshRequest& q,
                                                  double& s, double& r) {
  Refreshed done;
  done.position = q.position;
  if (q.anchored) {
    const Point2d pos = q.position;
    const Point2d coarsePos = q.coarsePosition;
    const double maxShift = options_.refresh.anchorMaxShift;
    const int rad = static_cast<int>(std::ceil(maxShift)) + 1;
    double as = s;
    double ar = r;
    const Sighting a = poses_.refineAnchorPose(coarsePos, rad, as, ar, q.thoroughRoll, q.freedom);
    const double px = levels_.coarsePixel();
    Point2d coarseAnchor = coarsePos;
    bool coarseOk = false;
    // The designation, resampled for the current pose, must itself be textured (a smooth
    // feature magnified several times is not) for its peak to be trusted.
    TextureOptions anchorTexture = options_.texture;
    anchorTexture.minStrongFraction = options_.refresh.anchorMinStrongFraction;
    const bool textured = assessTexture(levels_.coarse.anchor.texture(), anchorTexture).textured;
    if (a.searched && textured && a.score >= options_.refresh.anchorMinScore &&
        distance(a.pos, coarsePos) <= maxShift * px) {
      coarseAnchor = towards(coarsePos, a.pos, q.anchorWeight);
      coarseOk = true;
      s = as;
      r = ar;
      scales_.note(s, q.cycle);
    }
    bool fovealOk = false;
    // After a roll jolt (thoroughRoll) the foveal template, rebuilt from its source for the
    // new roll, is the doubtful one and the coarse anchor's thorough roll refinement leads.
    const bool fovealLeads = q.fovealPosition && !q.thoroughRoll;
    bool fovealAnchor = levels_.foveal.active && levels_.fovealAnchorUsable(s);
    if (fovealAnchor) {
      const int frad = options_.foveal.radius;
      const Point2d c = fovealLeads || !coarseOk ? pos : coarseAnchor;
      if (levels_.prepareFoveal(img, c)) {
        const Sighting f = search_.foveal(levels_.anchorTemplate(levels_.foveal, s, r), c, frad);
        const bool ftex = assessTexture(levels_.foveal.anchor.texture(), anchorTexture).textured;
        // Two against one: when the tracked position and the coarse anchor agree and the
        // foveal anchor's peak is away from both, that peak is the outlier (a neighbouring
        // period of a regular texture such as brick, not parallax, which moves the coarse
        // anchor alone).
        const double agree = kAnchorAgreement * levels_.fovealPixel;
        const bool outvoted = coarseOk && distance(pos, coarseAnchor) <= agree &&
                              distance(f.pos, pos) > agree && distance(f.pos, coarseAnchor) > agree;
        if (f.searched && ftex && f.score >= options_.refresh.anchorMinScore &&
            distance(f.pos, c) <= options_.foveal.maxDisagreement * px && !outvoted) {
          done.position = towards(pos, f.pos, q.anchorWeight);
          fovealOk = true;
        }
        // A foveal anchor without texture (a smooth feature magnified) measures nothing: the
        // coarse anchor then leads as when the anchor is too magnified to be built.
        fovealAnchor = ftex;
      }
    }
    if (fovealOk) {
      done.anchored = true;
    } else if (coarseOk && (!fovealLeads || !fovealAnchor)) {
      done.position = coarseAnchor;
      done.anchored = true;
    } else if (coarseOk) {
      // The foveal position stays; the coarse anchor only confirms it when it agrees to
      // within the levels' tolerance.
      done.anchored = distance(coarseAnchor, pos) <= options_.foveal.maxDisagreement * px;
    }
  }
  if (q.requireAnchor && !done.anchored) return std::nullopt;
  levels_.captureSource(levels_.coarse, img, done.position, s, r);
  if (levels_.foveal.active) {
    // Follow the feature's size: the foveal window keeps its footprint on the feature.
    const double want = levels_.wantedFovealPixel(s);
    if (std::abs(std::log(want / levels_.fovealPixel)) > std::log(1.3)) {
      levels_.configureFoveal(want);
    }
    levels_.captureSource(levels_.foveal, img, done.position, s, r);
  }
  cyclesSinceRefresh_ = 0;
  return done;
}

}  // namespace vsr::detail
