// SPDX-License-Identifier: GPL-2.0-or-later
#include "refresh_decision.h"

#include <cmath>

namespace vsr::detail {

std::string refreshReasonName(RefreshReason reason) {
  switch (reason) {
    case RefreshReason::kNotSeen: return "not seen";
    case RefreshReason::kPolicyNever: return "policy never";
    case RefreshReason::kNotDue: return "not due";
    case RefreshReason::kDue: return "due";
    case RefreshReason::kNothingMoved: return "nothing moved";
    case RefreshReason::kCoarseMissed: return "coarse missed";
    case RefreshReason::kCoarseDecay: return "coarse decay";
    case RefreshReason::kFovealDecay: return "foveal decay";
    case RefreshReason::kScaleMoved: return "scale moved";
    case RefreshReason::kRollMoved: return "roll moved";
    case RefreshReason::kWeakUnanchored: return "weak, unanchored";
  }
  return "unknown";
}

namespace {

// The adaptive policy's trigger, or kNothingMoved.
RefreshReason adaptiveTrigger(const CycleMeasurement& m, const TemplateState& t,
                              const TrackerOptions::Refresh& refresh) {
  const double cRef = std::isfinite(t.coarseRefScore) ? t.coarseRefScore : 1.0;
  const double fRef = std::isfinite(t.fovealRefScore) ? t.fovealRefScore : 1.0;
  if (!m.coarseOk) return RefreshReason::kCoarseMissed;
  if (m.coarseScore < refresh.scoreDecay * cRef) return RefreshReason::kCoarseDecay;
  if (m.fovealActive && (!m.fovealOk || m.fovealScore < refresh.scoreDecay * fRef)) {
    return RefreshReason::kFovealDecay;
  }
  if (std::abs(m.scale / t.sourceScale - 1.0) > refresh.scaleChange) {
    return RefreshReason::kScaleMoved;
  }
  if (std::abs(m.rollDeg - t.sourceRollDeg) > refresh.rollChangeDeg) {
    return RefreshReason::kRollMoved;
  }
  return RefreshReason::kNothingMoved;
}

}  // namespace

RefreshDecision decideRefresh(const CycleMeasurement& m, const TemplateState& t,
                              const TrackerOptions::Refresh& refresh,
                              const TrackerOptions::Accept& accept) {
  RefreshDecision d;
  if (!m.coarseOk && !m.fovealOk) {
    d.reason = RefreshReason::kNotSeen;
    return d;
  }
  const bool adaptive = refresh.policy == RefreshPolicy::kAdaptive;
  switch (refresh.policy) {
    case RefreshPolicy::kNever: d.reason = RefreshReason::kPolicyNever; return d;
    case RefreshPolicy::kEveryN:
      d.reason =
          t.cyclesSinceRefresh >= refresh.everyN ? RefreshReason::kDue : RefreshReason::kNotDue;
      break;
    case RefreshPolicy::kAdaptive: d.reason = adaptiveTrigger(m, t, refresh); break;
  }
  if (d.reason == RefreshReason::kNotDue || d.reason == RefreshReason::kNothingMoved) return d;
  // A doubtful sighting refreshes only when the designation confirms it (adaptive policy).
  const bool confident = m.score >= accept.weakScore;
  if (adaptive && !confident && !refresh.anchored) {
    d.reason = RefreshReason::kWeakUnanchored;
    return d;
  }
  d.refresh = true;
  d.anchored = refresh.anchored;
  d.anchorWeight = refresh.anchored ? refresh.anchorWeight : 0.0;
  d.requireAnchor = adaptive && !confident;
  d.thoroughRoll =
      m.bankSearched || std::abs(m.rollDeg - t.sourceRollDeg) > 0.5 * refresh.rollChangeDeg;
  return d;
}

}  // namespace vsr::detail
