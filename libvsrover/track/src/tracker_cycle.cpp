// SPDX-License-Identifier: GPL-2.0-or-later
// One cycle of vsrSignCorrelationTracker: the prediction, then either the tracking steps (coarse
// level, foveal level, classification, refresh, motion model) or one cycle of the search after
// loss (reacquisition.h).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "refresh_decision.h"
#include "tracker_impl.h"

#include "vsrover/core/error.h"

namespace {

using vsr::Point2d;
using vsr::detail::kWholeImage;

// A coarse score below this fraction of its decay reference has the pose probed when the bank
// did not run (PoseRefiner::refineOnMildDecay()).
constexpr double kMildDecay = 0.96;

}  // namespace

vsrSignCorrelationTracker::Impl::Impl(const vsr::TrackerOptions& o) : options(o) {
  options.validate();
}

vsr::detail::PoseFreedom vsrSignCorrelationTracker::Impl::freedom() const {
  return {options.roll.enabled && !rollHint, options.scale.enabled && !scaleHint};
}

vsr::Point2d vsrSignCorrelationTracker::Impl::searchTarget() const {
  if (!initialised) return {};
  const vsr::TrackState st = result.state;
  if (st != vsr::TrackState::kLost && st != vsr::TrackState::kSearching) return result.position;
  return reacquisition.target(imageSize);
}

double vsrSignCorrelationTracker::Impl::predictScale(const vsr::TrackResult& prev,
                                                     bool lostBefore) {
  const vsr::TrackerOptions::Scale& so = options.scale;
  double s = prev.scale;
  if (scaleHint) {
    s = *scaleHint;
    // A hint that takes over from the tracker's own estimate gives the magnification against
    // the designation; the current templates keep their appearance (their sources are
    // relabelled by the ratio, so they are rebuilt at the scale they were tracked at) and only
    // the anchors, rebuilt from the designation, follow the hint at once.
    const double was = std::clamp(prev.scale * (options.search.predict ? scales.rate() : 1.0),
                                  so.minScale, so.maxScale);
    const double k = std::clamp(s, so.minScale, so.maxScale) / was;
    if (!scaleHinted && !lostBefore && std::abs(std::log(k)) > 1e-3) {
      levels.coarse.sourceScale *= k;
      levels.coarse.builtScale = vsr::kNaN;
      levels.foveal.sourceScale *= k;
      levels.foveal.builtScale = vsr::kNaN;
    }
  } else if (so.enabled && options.search.predict && !lostBefore) {
    s *= scales.rate();
  }
  s = std::clamp(s, so.minScale, so.maxScale);
  if (!so.enabled && !scaleHint) s = 1.0;
  return s;
}

vsr::TrackResult vsrSignCorrelationTracker::Impl::cycle(const vsr::GrayView& img) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!initialised) {
    throw vsr::InvalidArgument("vsrSignCorrelationTracker: track() before initTracking()");
  }
  if (img.size() != imageSize) {
    throw vsr::SizeError("vsrSignCorrelationTracker: image " + vsr::toString(img.size()) +
                         " differs from the " + vsr::toString(imageSize) + " designation image");
  }
  const vsr::TrackResult prev = result;
  const Point2d hint = motionHint;
  motionHint = {};

  // Prediction.
  const bool lostBefore =
      prev.state == vsr::TrackState::kLost || prev.state == vsr::TrackState::kSearching;
  Work w;
  w.pred = Point2d{prev.position.x + hint.x, prev.position.y + hint.y};
  if (options.search.predict && !lostBefore) {
    w.pred.x += velocity.x;
    w.pred.y += velocity.y;
  }
  w.s = predictScale(prev, lostBefore);
  w.r = rollHint ? *rollHint : (options.roll.enabled ? prev.rollDeg : 0.0);

  scaleHinted = scaleHint.has_value();
  levels.processCoarse(img);

  vsr::TrackResult out;
  if (lostBefore) {
    out = reacquisition.search(img, prev, w.pred, w.s, w.r, freedom());
    if (out.state != vsr::TrackState::kSearching) {
      // Re-acquired: the motion model starts afresh.
      velocity = {};
      scales.reset();
    }
  } else {
    out = trackCycle(img, prev, w, hint);
  }
  out.cycle = prev.cycle + 1;
  result = out;
  result.micros =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

vsr::TrackResult vsrSignCorrelationTracker::Impl::trackCycle(const vsr::GrayView& img,
                                                             const vsr::TrackResult& prev, Work& w,
                                                             Point2d hint) {
  vsr::TrackResult out;
  out.cycle = prev.cycle + 1;
  w.radius = search.windowRadius(prev.misses);

  searchCoarseLevel(w, prev, out);
  out.coarseScore = w.coarseOk ? w.coarse.score : 0.0;
  searchFovealLevel(img, w);
  out.fovealScore = w.fovealOk ? w.foveal.score : 0.0;
  classify(w, prev, out);
  refreshIfDue(img, w, out);

  // Motion model.
  if (w.seen()) {
    const double a = options.search.velocitySmoothing;
    const Point2d d{out.position.x - prev.position.x - hint.x,
                    out.position.y - prev.position.y - hint.y};
    velocity = Point2d{a * d.x + (1.0 - a) * velocity.x, a * d.y + (1.0 - a) * velocity.y};
  }
  reacquisition.noteTracked(out.position, out.state);
  return out;
}

void vsrSignCorrelationTracker::Impl::searchCoarseLevel(Work& w, const vsr::TrackResult& prev,
                                                        vsr::TrackResult& out) {
  vsr::detail::Level& coarse = levels.coarse;
  levels.ensureTemplate(coarse, w.s, w.r);
  w.coarse = search.coarse(coarse.templ, w.pred, w.radius);
  w.coarseOk = search.acceptNormal(w.coarse);
  const double decayRef = std::isfinite(coarse.refScore) ? coarse.refScore : 1.0;
  const bool decayed = !w.coarseOk || w.coarse.score < options.search.bankDecay * decayRef;
  if (decayed && (options.roll.enabled || options.scale.enabled)) {
    const int brad = w.coarseOk ? 2 : w.radius;
    double bs = w.s;
    double br = w.r;
    const vsr::detail::Sighting b =
        poses.bankSearch(w.coarseOk ? w.coarse.pos : w.pred, brad, bs, br, w.coarse, freedom());
    out.bankSearched = true;
    // Recovering from a miss with many hypotheses needs the stricter score (the best of many
    // unrelated correlations is higher than that of one).
    const bool good =
        w.coarseOk ? search.acceptNormal(b) : b.score >= options.accept.reacquireScore;
    if (b.score > w.coarse.score && good) {
      w.coarse = b;
      w.coarseOk = true;
      if (std::abs(std::log(bs / w.s)) > 1e-6) scales.note(bs, out.cycle);
      w.s = bs;
      w.r = br;
      levels.ensureTemplate(coarse, w.s, w.r);
    }
  }
  if (w.coarseOk && !out.bankSearched && w.coarse.score < kMildDecay * decayRef) {
    const std::optional<double> probed = poses.refineOnMildDecay(w.coarse, w.s, w.r, freedom());
    if (probed && *probed != prev.scale) scales.note(w.s, out.cycle);
  }
  if (!w.coarseOk && options.search.wholeImageFallback && w.radius != kWholeImage) {
    const vsr::detail::Sighting whole = search.coarse(coarse.templ, w.pred, kWholeImage);
    out.wholeImageSearched = true;
    if (search.acceptFallback(whole, w.pred)) {
      w.coarse = whole;
      w.coarseOk = true;
    }
  }
}

void vsrSignCorrelationTracker::Impl::searchFovealLevel(const vsr::GrayView& img, Work& w) {
  if (!levels.foveal.active) return;
  const Point2d centre = w.coarseOk ? w.coarse.pos : w.pred;
  const int frad = w.coarseOk ? options.foveal.radius : 2 * options.foveal.radius;
  levels.ensureTemplate(levels.foveal, w.s, w.r);
  if (!levels.prepareFoveal(img, centre)) return;
  w.foveal = search.foveal(levels.foveal.templ, centre, frad);
  w.fovealOk = w.coarseOk ? search.acceptFovealNear(w.foveal, w.coarse.pos)
                          : search.acceptFovealAlone(w.foveal);
}

void vsrSignCorrelationTracker::Impl::classify(const Work& w, const vsr::TrackResult& prev,
                                               vsr::TrackResult& out) const {
  if (w.seen()) {
    out.position = w.fovealOk ? w.foveal.pos : w.coarse.pos;
    out.level = w.fovealOk ? vsr::TrackLevel::kFoveal : vsr::TrackLevel::kCoarse;
    out.score = w.coarseOk ? w.coarse.score : w.foveal.score;
    out.misses = 0;
    out.state =
        out.score >= options.accept.weakScore ? vsr::TrackState::kTracking : vsr::TrackState::kWeak;
  } else {
    out.position = w.pred;
    out.level = vsr::TrackLevel::kNone;
    out.score = 0.0;
    out.misses = prev.misses + 1;
    out.state = reacquisition.stateAfterMisses(out.misses);
  }
  out.scale = w.s;
  out.rollDeg = w.r;
}

void vsrSignCorrelationTracker::Impl::refreshIfDue(const vsr::GrayView& img, const Work& w,
                                                   vsr::TrackResult& out) {
  refresher.countCycle();
  vsr::detail::Level& coarse = levels.coarse;
  vsr::detail::Level& foveal = levels.foveal;
  // The decay references: the levels' scores one cycle after the refresh.
  if (w.seen() && refresher.cyclesSinceRefresh() == 1) {
    if (w.coarseOk && !std::isfinite(coarse.refScore)) coarse.refScore = w.coarse.score;
    if (w.fovealOk && !std::isfinite(foveal.refScore)) foveal.refScore = w.foveal.score;
  }
  vsr::detail::CycleMeasurement m;
  m.coarseOk = w.coarseOk;
  m.coarseScore = w.coarse.score;
  m.fovealActive = foveal.active;
  m.fovealOk = w.fovealOk;
  m.fovealScore = w.foveal.score;
  m.score = out.score;
  m.scale = w.s;
  m.rollDeg = w.r;
  m.bankSearched = out.bankSearched;
  vsr::detail::TemplateState t;
  t.cyclesSinceRefresh = refresher.cyclesSinceRefresh();
  t.coarseRefScore = coarse.refScore;
  t.fovealRefScore = foveal.refScore;
  t.sourceScale = coarse.sourceScale;
  t.sourceRollDeg = coarse.sourceRoll;
  const vsr::detail::RefreshDecision d =
      vsr::detail::decideRefresh(m, t, options.refresh, options.accept);
  if (!d.refresh) return;

  vsr::detail::RefreshRequest q;
  q.position = out.position;
  q.coarsePosition = w.coarseOk ? w.coarse.pos : out.position;
  q.fovealPosition = out.level == vsr::TrackLevel::kFoveal;
  q.anchored = d.anchored;
  q.anchorWeight = d.anchorWeight;
  q.requireAnchor = d.requireAnchor;
  q.thoroughRoll = d.thoroughRoll;
  q.cycle = out.cycle;
  q.freedom = freedom();
  double rs = w.s;
  double rr = w.r;
  if (const auto done = refresher.refresh(img, q, rs, rr)) {
    out.position = done->position;
    out.refreshed = true;
    out.anchored = done->anchored;
    out.scale = rs;
    out.rollDeg = rr;
  }
}
