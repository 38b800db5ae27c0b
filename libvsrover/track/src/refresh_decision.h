// SPDX-License-Identifier: GPL-2.0-or-later
// Private to track/: whether a tracking cycle refreshes its templates, and how (a pure function
// of what the cycle measured, the refresh state and the options).
#pragma once

#include <limits>
#include <string>

#include "vsrover/track/tracker_options.h"

namespace vsr::detail {

// What a tracking cycle measured, as the refresh decision sees it.
struct CycleMeasurement {
  bool coarseOk = false;     // the coarse level accepted a sighting
  double coarseScore = 0.0;  // its score
  bool fovealActive = false;
  bool fovealOk = false;     // the foveal level accepted a sighting
  double fovealScore = 0.0;  // its score
  double score = 0.0;        // the cycle's score (TrackResult::score)
  double scale = 1.0;        // the cycle's pose estimate
  double rollDeg = 0.0;
  bool bankSearched = false;  // the roll/scale bank ran this cycle
};

// The state of the current templates.
struct TemplateState {
  long cyclesSinceRefresh = 0;  // cycles since the last refresh, this one included
  // Scores one cycle after the last refresh (decay references); NaN while unmeasured (the
  // adaptive policy then takes 1).
  double coarseRefScore = std::numeric_limits<double>::quiet_NaN();
  double fovealRefScore = std::numeric_limits<double>::quiet_NaN();
  // Pose of the coarse template's source.
  double sourceScale = 1.0;
  double sourceRollDeg = 0.0;
};

// Why a cycle refreshes or does not.
enum class RefreshReason {
  kNotSeen,         // no sighting this cycle: nothing to cut a template from
  kPolicyNever,     // RefreshPolicy::kNever
  kNotDue,          // kEveryN: fewer than everyN cycles since the last refresh
  kDue,             // kEveryN: everyN cycles since the last refresh
  kNothingMoved,    // kAdaptive: no decay, no pose change
  kCoarseMissed,    // kAdaptive: only the foveal level saw the target
  kCoarseDecay,     // kAdaptive: the coarse score fell below scoreDecay of its reference
  kFovealDecay,     // kAdaptive: the foveal level missed, or its score decayed likewise
  kScaleMoved,      // kAdaptive: the scale moved by more than scaleChange from the template's
  kRollMoved,       // kAdaptive: the roll moved by more than rollChangeDeg from the template's
  kWeakUnanchored,  // kAdaptive: would refresh, but the sighting is weak and nothing can
                    // confirm it (refresh.anchored is off)
};

// "not seen", "policy never", ...
std::string refreshReasonName(RefreshReason reason);

// How a cycle refreshes.
struct RefreshDecision {
  bool refresh = false;
  RefreshReason reason = RefreshReason::kNotSeen;
  // Measure the new template's position (and pose) against the designation first.
  bool anchored = false;
  // Fraction of the anchor's correction applied (refresh.anchorWeight; 0 unless anchored).
  double anchorWeight = 0.0;
  // Refresh only when the anchor confirms the position (a weak sighting, adaptive policy).
  bool requireAnchor = false;
  // Refine the roll in several moves: the tracker only just noticed it (the bank ran, or the
  // roll moved by half of rollChangeDeg since the template).
  bool thoroughRoll = false;
};

// The refresh decision of a cycle. Only a cycle that accepted a sighting on either level
// refreshes. The adaptive policy refreshes when the sighting is only foveal, a level's score
// decayed, or the pose moved (the reason is the first of these that applies, in that order); a
// weak sighting (score below accept.weakScore) then refreshes only anchored, and only if the
// anchor confirms it. The every-N policy refreshes when N cycles have passed, whatever the score.
RefreshDecision decideRefresh(const CycleMeasurement& m, const TemplateState& t,
                              const TrackerOptions::Refresh& refresh,
                              const TrackerOptions::Accept& accept);

}  // namespace vsr::detail
