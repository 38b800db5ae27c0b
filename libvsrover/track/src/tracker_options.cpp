// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/tracker_options.h"

#include <cmath>
#include <string>

#include "vsrover/core/error.h"
#include "vsrover/core/format.h"
#include "vsrover/correlate/sign_template.h"
#include "vsrover/track/track_result.h"

namespace vsr {
namespace {

void inRange(const char* field, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw InvalidArgument(std::string("tracker option ") + field + " = " + formatNumber(v) +
                          " is outside [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  }
}

void atLeast(const char* field, int v, int lo) {
  if (v < lo) {
    throw InvalidArgument(std::string("tracker option ") + field + " = " + std::to_string(v) +
                          " must be >= " + std::to_string(lo));
  }
}

// Integer sizes have an upper bound too: a window grows with the square of its radius, so a typo
// (radius 100000) would otherwise allocate gigabytes before anything else went wrong.
void within(const char* field, int v, int lo, int hi) {
  if (v < lo || v > hi) {
    throw InvalidArgument(std::string("tracker option ") + field + " = " + std::to_string(v) +
                          " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

void checkTemplate(const char* field, Size s) {
  if (s.width < SignTemplate::kMinSide || s.height < SignTemplate::kMinSide ||
      s.width > SignTemplate::kMaxSide || s.height > SignTemplate::kMaxSide) {
    throw InvalidArgument(std::string("tracker option ") + field + " = " + toString(s) +
                          " is outside " + std::to_string(SignTemplate::kMinSide) + ".." +
                          std::to_string(SignTemplate::kMaxSide) + " pixels per side");
  }
}

}  // namespace

std::string refreshPolicyName(RefreshPolicy p) {
  switch (p) {
    case RefreshPolicy::kEveryN: return "every_n";
    case RefreshPolicy::kAdaptive: return "adaptive";
    case RefreshPolicy::kNever: return "never";
  }
  return "unknown";
}

RefreshPolicy parseRefreshPolicy(const std::string& name) {
  for (auto p : {RefreshPolicy::kEveryN, RefreshPolicy::kAdaptive, RefreshPolicy::kNever}) {
    if (name == refreshPolicyName(p)) return p;
  }
  throw InvalidArgument("unknown refresh policy '" + name +
                        "' (expected every_n, adaptive or never)");
}

std::string trackStateName(TrackState s) {
  switch (s) {
    case TrackState::kIdle: return "idle";
    case TrackState::kTracking: return "tracking";
    case TrackState::kWeak: return "weak";
    case TrackState::kLost: return "lost";
    case TrackState::kSearching: return "searching";
  }
  return "unknown";
}

std::string trackLevelName(TrackLevel l) {
  switch (l) {
    case TrackLevel::kNone: return "none";
    case TrackLevel::kCoarse: return "coarse";
    case TrackLevel::kFoveal: return "foveal";
  }
  return "unknown";
}

void SearchPatternOptions::validate() const {
  inRange("loss.pattern.step", step, 0.01, 10.0);
  atLeast("loss.pattern.rings", rings, 0);
  if (rings > 50)
    throw InvalidArgument("tracker option loss.pattern.rings = " + std::to_string(rings) +
                          " must be <= 50");
  atLeast("loss.pattern.dwellCycles", dwellCycles, 1);
}

void TrackerOptions::Accept::validate() const {
  inRange("accept.minScore", minScore, 0.5, 1.0);
  inRange("accept.weakScore", weakScore, minScore, 1.0);
  inRange("accept.maxRatio", maxRatio, 0.0, 1.0);
  inRange("accept.reacquireScore", reacquireScore, minScore, 1.0);
  inRange("accept.maxJump", maxJump, 0.0, 1e6);
  inRange("accept.preferNearMargin", preferNearMargin, 0.0, 1.0);
}

void TrackerOptions::Search::validate() const {
  inRange("search.velocitySmoothing", velocitySmoothing, 0.0, 1.0);
  within("search.radius", radius, 0, kMaxSearchRadius);
  within("search.growPerMiss", growPerMiss, 0, kMaxSearchRadius);
  inRange("search.bankDecay", bankDecay, 0.0, 1.0);
}

void TrackerOptions::Refresh::validate() const {
  atLeast("refresh.everyN", everyN, 1);
  inRange("refresh.scoreDecay", scoreDecay, 0.0, 1.0);
  inRange("refresh.scaleChange", scaleChange, 0.001, 10.0);
  inRange("refresh.rollChangeDeg", rollChangeDeg, 0.01, 180.0);
  inRange("refresh.anchorMinScore", anchorMinScore, 0.5, 1.0);
  inRange("refresh.anchorMaxShift", anchorMaxShift, 0.0, 100.0);
  inRange("refresh.anchorWeight", anchorWeight, 0.0, 1.0);
  inRange("refresh.anchorMinStrongFraction", anchorMinStrongFraction, 0.0, 1.0);
}

void TrackerOptions::Roll::validate() const {
  inRange("roll.rangeDeg", rangeDeg, 0.0, 45.0);
  inRange("roll.stepDeg", stepDeg, 0.1, 45.0);
}

void TrackerOptions::Scale::validate() const {
  inRange("scale.step", step, 1.001, 2.0);
  inRange("scale.minScale", minScale, 0.05, 1.0);
  inRange("scale.maxScale", maxScale, 1.0, 100.0);
}

void TrackerOptions::Foveal::validate() const {
  checkTemplate("foveal.templateSize", templateSize);
  try {
    dog.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("tracker option foveal.dog: ") + e.what());
  }
  inRange("foveal.weakThreshold", weakThreshold, 0.0, 255.0);
  inRange("foveal.minStrongFraction", minStrongFraction, 0.0, 1.0);
  within("foveal.radius", radius, 1, kMaxRadius);
  inRange("foveal.maxDisagreement", maxDisagreement, 0.0, 100.0);
  inRange("foveal.anchorMaxScale", anchorMaxScale, 1.0, 100.0);
}

void TrackerOptions::Loss::validate() const {
  atLeast("loss.lossCount", lossCount, 1);
  pattern.validate();
}

void TrackerOptions::validate() const {
  try {
    frontEnd.validate();
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("tracker option frontEnd: ") + e.what());
  }
  checkTemplate("templateSize", templateSize);
  texture.validate();
  accept.validate();
  search.validate();
  refresh.validate();
  roll.validate();
  scale.validate();
  foveal.validate();
  loss.validate();
}

TrackerOptions TrackerOptions::paper() {
  TrackerOptions o;
  o.accept.maxRatio = 1.0;  // the paper had no second-peak test ("false positives")
  o.accept.weakScore = o.accept.minScore;
  o.accept.reacquireScore = o.accept.minScore;
  o.accept.preferNearMargin = 0.0;  // the paper took the highest peak
  o.search.predict = false;
  o.search.radius = 0;  // peak over the whole image
  o.search.growPerMiss = 0;
  o.search.wholeImageFallback = false;
  o.refresh.policy = RefreshPolicy::kEveryN;
  o.refresh.everyN = 5;
  o.refresh.anchored = false;
  o.roll.enabled = false;
  o.scale.enabled = false;
  o.foveal.enabled = false;
  return o;
}

TrackerOptions TrackerOptions::preset(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "default") return TrackerOptions{};
  throw InvalidArgument("unknown tracker preset '" + name + "' (expected paper or default)");
}

}  // namespace vsr
