// SPDX-License-Identifier: GPL-2.0-or-later
#include "reacquisition.h"

#include <vector>

namespace vsr::detail {

TrackState Reacquisition::stateAfterMisses(int misses) const {
  return misses >= options_.loss.lossCount ? TrackState::kLost : TrackState::kWeak;
}

void Reacquisition::restart(Point2d p) {
  searchCycles_ = 0;
  lastSeen_ = p;
}

void Reacquisition::noteTracked(Point2d position, TrackState state) {
  lastSeen_ = position;
  if (state == TrackState::kLost) searchCycles_ = 0;
}

TrackResult Reacquisition::search(const GrayView& img, const TrackResult& prev, Point2d pred,
                                  double s, double r, PoseFreedom freedom) {
  TrackResult out;
  out.cycle = prev.cycle + 1;
  lastSeen_ = pred;
  ++searchCycles_;
  // Whole-image search with the current template, the designation and (roll free) rolled
  // designation templates.
  Sighting best;
  double bestR = r;
  levels_.ensureTemplate(levels_.coarse, s, r);
  best = search_.coarse(levels_.coarse.templ, pred, kWholeImage);
  std::vector<double> rolls{r};
  if (freedom.roll) {
    for (double d = options_.roll.stepDeg; d <= options_.roll.rangeDeg + 1e-9;
         d += options_.roll.stepDeg) {
      rolls.push_back(r - d);
      rolls.push_back(r + d);
    }
  }
  for (double rr : rolls) {
    const Sighting a =
        search_.coarse(levels_.buildAnchor(levels_.coarse, s, rr), pred, kWholeImage);
    if (search_.acceptStrict(a) && (!search_.acceptStrict(best) || a.score > best.score)) {
      best = a;
      bestR = rr;
    }
  }
  out.wholeImageSearched = true;
  out.scale = s;
  if (!search_.acceptStrict(best)) {
    out.position = pred;
    out.state = TrackState::kSearching;
    out.misses = prev.misses + 1;
    out.rollDeg = r;
    return out;
  }

  r = bestR;
  Point2d pos = best.pos;
  double fs = 0.0;
  if (levels_.foveal.active && levels_.prepareFoveal(img, pos)) {
    // Re-acquisition: take the foveal template from the designation when it is still sharp.
    const SignTemplate t = levels_.fovealAnchorUsable(s) ? levels_.buildAnchor(levels_.foveal, s, r)
                                                         : levels_.build(levels_.foveal, s, r);
    const Sighting f = search_.foveal(t, pos, options_.foveal.radius);
    if (search_.acceptFovealNear(f, pos)) {
      pos = f.pos;
      fs = f.score;
    }
  }
  // Restart from the designation at the re-acquired pose.
  RefreshRequest q;
  q.position = pos;
  q.coarsePosition = best.pos;
  q.fovealPosition = fs > 0.0;
  q.anchored = true;
  q.anchorWeight = options_.refresh.anchorWeight;
  q.cycle = out.cycle;
  q.freedom = freedom;
  const std::optional<Refreshed> done = refresher_.refresh(img, q, s, r);
  if (done) pos = done->position;
  out.scale = s;
  out.position = pos;
  out.score = best.score;
  out.coarseScore = best.score;
  out.fovealScore = fs;
  out.level = fs > 0.0 ? TrackLevel::kFoveal : TrackLevel::kCoarse;
  out.state = best.score >= options_.accept.weakScore ? TrackState::kTracking : TrackState::kWeak;
  out.misses = 0;
  out.rollDeg = r;
  out.refreshed = true;
  out.anchored = done && done->anchored;
  lastSeen_ = pos;
  searchCycles_ = 0;
  return out;
}

Point2d Reacquisition::target(Size image) const {
  const Point2d o = pattern_.pixelOffset(pattern_.indexAt(searchCycles_), image);
  return {lastSeen_.x + o.x, lastSeen_.y + o.y};
}

int Reacquisition::step() const {
  return pattern_.indexAt(searchCycles_);
}

}  // namespace vsr::detail
