// SPDX-License-Identifier: GPL-2.0-or-later
#include "refresh_decision.h"

#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "vsrover/track/tracker_options.h"

namespace vsr::detail {
namespace {

constexpr double kUnmeasured = std::numeric_limits<double>::quiet_NaN();

// A good cycle of both levels at the template's own pose, references measured.
CycleMeasurement goodCycle() {
  CycleMeasurement m;
  m.coarseOk = true;
  m.coarseScore = 0.9;
  m.fovealActive = true;
  m.fovealOk = true;
  m.fovealScore = 0.88;
  m.score = 0.9;
  m.scale = 1.2;
  m.rollDeg = 3.0;
  return m;
}

TemplateState freshTemplates() {
  TemplateState t;
  t.cyclesSinceRefresh = 2;
  t.coarseRefScore = 0.92;
  t.fovealRefScore = 0.9;
  t.sourceScale = 1.2;
  t.sourceRollDeg = 3.0;
  return t;
}

RefreshDecision decide(const CycleMeasurement& m, const TemplateState& t,
                       const TrackerOptions& o = TrackerOptions{}) {
  return decideRefresh(m, t, o.refresh, o.accept);
}

// ---- any policy ----------------------------------------------------------------------------

TEST(RefreshDecision, NoSightingNeverRefreshes) {
  CycleMeasurement m = goodCycle();
  m.coarseOk = false;
  m.fovealOk = false;
  m.score = 0.0;
  TemplateState t = freshTemplates();
  t.cyclesSinceRefresh = 50;
  for (const RefreshPolicy p :
       {RefreshPolicy::kAdaptive, RefreshPolicy::kEveryN, RefreshPolicy::kNever}) {
    TrackerOptions o;
    o.refresh.policy = p;
    const RefreshDecision d = decide(m, t, o);
    EXPECT_FALSE(d.refresh) << refreshPolicyName(p);
    EXPECT_EQ(d.reason, RefreshReason::kNotSeen) << refreshPolicyName(p);
  }
}

TEST(RefreshDecision, PolicyNeverKeepsTheTemplatesWhateverMoved) {
  TrackerOptions o;
  o.refresh.policy = RefreshPolicy::kNever;
  CycleMeasurement m = goodCycle();
  m.coarseScore = 0.55;  // decayed
  m.scale = 3.0;         // and moved
  TemplateState t = freshTemplates();
  t.cyclesSinceRefresh = 100;
  const RefreshDecision d = decide(m, t, o);
  EXPECT_FALSE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kPolicyNever);
}

// ---- the paper's every-N policy ---------------------------------------------------------------

TEST(RefreshDecision, PaperPresetRefreshesEveryFifthCycleAtTheTrackedPosition) {
  const TrackerOptions o = TrackerOptions::paper();
  ASSERT_EQ(o.refresh.everyN, 5);
  TemplateState t = freshTemplates();
  for (long k = 1; k <= 4; ++k) {
    t.cyclesSinceRefresh = k;
    const RefreshDecision d = decide(goodCycle(), t, o);
    EXPECT_FALSE(d.refresh) << k;
    EXPECT_EQ(d.reason, RefreshReason::kNotDue) << k;
  }
  t.cyclesSinceRefresh = 5;
  const RefreshDecision d = decide(goodCycle(), t, o);
  EXPECT_TRUE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kDue);
  EXPECT_FALSE(d.anchored);  // the paper cuts the template at the tracked position
  EXPECT_EQ(d.anchorWeight, 0.0);
  EXPECT_FALSE(d.requireAnchor);
  t.cyclesSinceRefresh = 6;  // a refresh the anchor refused: still due
  EXPECT_TRUE(decide(goodCycle(), t, o).refresh);
}

TEST(RefreshDecision, EveryNIgnoresDecayAndPoseAndRefreshesAWeakSightingUnconfirmed) {
  TrackerOptions o;
  o.refresh.policy = RefreshPolicy::kEveryN;
  o.refresh.everyN = 3;
  CycleMeasurement m = goodCycle();
  m.coarseScore = 0.5;
  m.score = 0.66;  // below weakScore
  m.scale = 2.0;
  TemplateState t = freshTemplates();
  t.cyclesSinceRefresh = 2;
  EXPECT_EQ(decide(m, t, o).reason, RefreshReason::kNotDue);
  t.cyclesSinceRefresh = 3;
  const RefreshDecision d = decide(m, t, o);
  EXPECT_TRUE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kDue);
  EXPECT_TRUE(d.anchored);  // the default options anchor
  EXPECT_DOUBLE_EQ(d.anchorWeight, o.refresh.anchorWeight);
  EXPECT_FALSE(d.requireAnchor);  // only the adaptive policy asks the anchor to confirm
}

// ---- the adaptive policy ----------------------------------------------------------------------

TEST(RefreshDecision, AdaptiveKeepsTemplatesThatStillMatch) {
  const RefreshDecision d = decide(goodCycle(), freshTemplates());
  EXPECT_FALSE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kNothingMoved);
}

TEST(RefreshDecision, AdaptiveRefreshesOnACoarseDecayBelowTheReference) {
  const TrackerOptions o;
  const TemplateState t = freshTemplates();
  CycleMeasurement m = goodCycle();
  m.coarseScore = o.refresh.scoreDecay * t.coarseRefScore;  // at the threshold: not decayed
  EXPECT_FALSE(decide(m, t).refresh);
  m.coarseScore -= 1e-6;
  const RefreshDecision d = decide(m, t);
  EXPECT_TRUE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kCoarseDecay);
}

TEST(RefreshDecision, AdaptiveTakesOneAsTheReferenceWhileUnmeasured) {
  const TrackerOptions o;
  TemplateState t = freshTemplates();
  t.coarseRefScore = kUnmeasured;
  t.fovealRefScore = kUnmeasured;
  CycleMeasurement m = goodCycle();
  m.coarseScore = o.refresh.scoreDecay - 0.01;  // decayed against 1, not against 0.92
  m.fovealScore = 0.9;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kCoarseDecay);
  t.coarseRefScore = 0.92;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kNothingMoved);
  m.fovealScore = o.refresh.scoreDecay - 0.01;  // likewise on the foveal level
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kFovealDecay);
  t.fovealRefScore = 0.9;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kNothingMoved);
}

TEST(RefreshDecision, AdaptiveRefreshesWhenOnlyTheFovealLevelSawTheTarget) {
  CycleMeasurement m = goodCycle();
  m.coarseOk = false;
  m.coarseScore = 0.1;  // not read: the level missed
  m.score = m.fovealScore;
  const RefreshDecision d = decide(m, freshTemplates());
  EXPECT_TRUE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kCoarseMissed);
}

TEST(RefreshDecision, AdaptiveRefreshesOnAFovealMissOrDecayWhileTheFovealLevelIsActive) {
  const TemplateState t = freshTemplates();
  CycleMeasurement m = goodCycle();
  m.fovealOk = false;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kFovealDecay);
  m.fovealActive = false;  // an inactive level misses every cycle: no reason to refresh
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kNothingMoved);
  m = goodCycle();
  m.fovealScore = 0.7;  // < 0.85 * 0.9
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kFovealDecay);
}

TEST(RefreshDecision, AdaptiveRefreshesWhenThePoseMovedFromTheTemplates) {
  const TrackerOptions o;
  const TemplateState t = freshTemplates();
  CycleMeasurement m = goodCycle();
  m.scale = t.sourceScale * (1.0 + o.refresh.scaleChange * 0.9);
  EXPECT_FALSE(decide(m, t).refresh);
  m.scale = t.sourceScale * (1.0 + o.refresh.scaleChange * 1.1);
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kScaleMoved);
  m.scale = t.sourceScale * (1.0 - o.refresh.scaleChange * 1.1);
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kScaleMoved);
  m = goodCycle();
  m.rollDeg = t.sourceRollDeg - o.refresh.rollChangeDeg - 0.1;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kRollMoved);
  m.rollDeg = t.sourceRollDeg + o.refresh.rollChangeDeg - 0.1;
  EXPECT_FALSE(decide(m, t).refresh);
}

TEST(RefreshDecision, AdaptiveNamesTheFirstReasonThatApplies) {
  CycleMeasurement m = goodCycle();
  m.coarseScore = 0.5;
  m.fovealOk = false;
  m.scale = 5.0;
  m.rollDeg = 40.0;
  const TemplateState t = freshTemplates();
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kCoarseDecay);
  m.coarseScore = 0.9;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kFovealDecay);
  m.fovealOk = true;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kScaleMoved);
  m.scale = t.sourceScale;
  EXPECT_EQ(decide(m, t).reason, RefreshReason::kRollMoved);
}

// ---- weak sightings and the anchor ----------------------------------------------------------

TEST(RefreshDecision, AdaptiveRefreshesAWeakSightingOnlyIfTheAnchorConfirmsIt) {
  TrackerOptions o;
  CycleMeasurement m = goodCycle();
  m.coarseScore = 0.7;
  m.score = o.accept.weakScore - 0.01;
  const TemplateState t = freshTemplates();
  RefreshDecision d = decide(m, t, o);
  EXPECT_TRUE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kCoarseDecay);
  EXPECT_TRUE(d.anchored);
  EXPECT_TRUE(d.requireAnchor);

  m.score = o.accept.weakScore;  // confident: refreshes whatever the anchor says
  d = decide(m, t, o);
  EXPECT_TRUE(d.refresh);
  EXPECT_FALSE(d.requireAnchor);

  o.refresh.anchored = false;  // nothing can confirm a weak sighting
  m.score = o.accept.weakScore - 0.01;
  d = decide(m, t, o);
  EXPECT_FALSE(d.refresh);
  EXPECT_EQ(d.reason, RefreshReason::kWeakUnanchored);
  m.score = o.accept.weakScore;
  d = decide(m, t, o);
  EXPECT_TRUE(d.refresh);
  EXPECT_FALSE(d.anchored);
  EXPECT_FALSE(d.requireAnchor);
}

TEST(RefreshDecision, TheAnchorWeightComesFromTheOptionsWhenAnchored) {
  TrackerOptions o;
  CycleMeasurement m = goodCycle();
  m.coarseScore = 0.5;
  for (const double w : {0.0, 0.25, 0.6, 1.0}) {
    o.refresh.anchorWeight = w;
    o.refresh.anchored = true;
    RefreshDecision d = decide(m, freshTemplates(), o);
    ASSERT_TRUE(d.refresh);
    EXPECT_TRUE(d.anchored) << w;  // a zero weight still measures the pose against the anchor
    EXPECT_DOUBLE_EQ(d.anchorWeight, w);
    o.refresh.anchored = false;
    d = decide(m, freshTemplates(), o);
    ASSERT_TRUE(d.refresh);
    EXPECT_FALSE(d.anchored);
    EXPECT_EQ(d.anchorWeight, 0.0) << w;
  }
}

TEST(RefreshDecision, RollIsRefinedThoroughlyAfterABankOrAHalfThresholdRollMove) {
  const TrackerOptions o;
  const TemplateState t = freshTemplates();
  CycleMeasurement m = goodCycle();
  m.coarseScore = 0.5;
  EXPECT_FALSE(decide(m, t).thoroughRoll);
  m.bankSearched = true;
  EXPECT_TRUE(decide(m, t).thoroughRoll);
  m.bankSearched = false;
  m.rollDeg = t.sourceRollDeg + 0.5 * o.refresh.rollChangeDeg + 0.01;
  EXPECT_TRUE(decide(m, t).thoroughRoll);
  m.rollDeg = t.sourceRollDeg - 0.5 * o.refresh.rollChangeDeg + 0.01;
  EXPECT_FALSE(decide(m, t).thoroughRoll);
}

TEST(RefreshDecision, ReasonsHaveDistinctNames) {
  std::set<std::string> names;
  for (const RefreshReason r :
       {RefreshReason::kNotSeen, RefreshReason::kPolicyNever, RefreshReason::kNotDue,
        RefreshReason::kDue, RefreshReason::kNothingMoved, RefreshReason::kCoarseMissed,
        RefreshReason::kCoarseDecay, RefreshReason::kFovealDecay, RefreshReason::kScaleMoved,
        RefreshReason::kRollMoved, RefreshReason::kWeakUnanchored}) {
    names.insert(refreshReasonName(r));
  }
  EXPECT_EQ(names.size(), 11u);
}

}  // namespace
}  // namespace vsr::detail
