// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/tracker_yaml.h"

#include "vsrover/config/correlator_yaml.h"

namespace vsr::config {
namespace {

using T = TrackerOptions;

const Fields<T::Accept>& acceptFields() {
  static const Fields<T::Accept> table{
      field("min_score", &T::Accept::minScore),
      field("weak_score", &T::Accept::weakScore),
      field("max_ratio", &T::Accept::maxRatio),
      field("reacquire_score", &T::Accept::reacquireScore),
      field("max_jump", &T::Accept::maxJump),
      field("prefer_near_margin", &T::Accept::preferNearMargin),
  };
  return table;
}

const Fields<T::Search>& trackerSearchFields() {
  static const Fields<T::Search> table{
      field("predict", &T::Search::predict),
      field("velocity_smoothing", &T::Search::velocitySmoothing),
      field("radius", &T::Search::radius),
      field("grow_per_miss", &T::Search::growPerMiss),
      field("whole_image_fallback", &T::Search::wholeImageFallback),
      field("bank_decay", &T::Search::bankDecay),
  };
  return table;
}

const Fields<T::Refresh>& refreshFields() {
  static const Fields<T::Refresh> table{
      field("policy", &T::Refresh::policy, byName(parseRefreshPolicy, refreshPolicyName)),
      field("every_n", &T::Refresh::everyN),
      field("score_decay", &T::Refresh::scoreDecay),
      field("scale_change", &T::Refresh::scaleChange),
      field("roll_change_deg", &T::Refresh::rollChangeDeg),
      field("anchored", &T::Refresh::anchored),
      field("anchor_min_score", &T::Refresh::anchorMinScore),
      field("anchor_max_shift", &T::Refresh::anchorMaxShift),
      field("anchor_weight", &T::Refresh::anchorWeight),
      field("anchor_min_strong_fraction", &T::Refresh::anchorMinStrongFraction),
  };
  return table;
}

const Fields<T::Roll>& rollFields() {
  static const Fields<T::Roll> table{
      field("enabled", &T::Roll::enabled),
      field("range_deg", &T::Roll::rangeDeg),
      field("step_deg", &T::Roll::stepDeg),
  };
  return table;
}

const Fields<T::Scale>& scaleFields() {
  static const Fields<T::Scale> table{
      field("enabled", &T::Scale::enabled),
      field("step", &T::Scale::step),
      field("min_scale", &T::Scale::minScale),
      field("max_scale", &T::Scale::maxScale),
  };
  return table;
}

const Fields<T::Foveal>& fovealFields() {
  static const Fields<T::Foveal> table{
      field("enabled", &T::Foveal::enabled),
      field("template_size", &T::Foveal::templateSize),
      field("dog", &T::Foveal::dog, DogCodec{}),
      field("weak_threshold", &T::Foveal::weakThreshold),
      field("min_strong_fraction", &T::Foveal::minStrongFraction),
      field("radius", &T::Foveal::radius),
      field("max_disagreement", &T::Foveal::maxDisagreement),
      field("anchor_max_scale", &T::Foveal::anchorMaxScale),
      field("follow_scale", &T::Foveal::followScale),
  };
  return table;
}

const Fields<SearchPatternOptions>& patternFields() {
  static const Fields<SearchPatternOptions> table{
      field("step", &SearchPatternOptions::step),
      field("rings", &SearchPatternOptions::rings),
      field("dwell_cycles", &SearchPatternOptions::dwellCycles),
  };
  return table;
}

const Fields<T::Loss>& lossFields() {
  static const Fields<T::Loss> table{
      field("loss_count", &T::Loss::lossCount),
      field("pattern", &T::Loss::pattern, patternFields()),
  };
  return table;
}

}  // namespace

const Fields<TrackerOptions>& trackerFields() {
  static const Fields<T> table{
      preset<T>(),
      field("front_end", &T::frontEnd, frontEndFields()),
      field("template_size", &T::templateSize),
      field("texture", &T::texture, textureFields()),
      field("subpixel", &T::subpixel, subpixelByName),
      field("accept", &T::accept, acceptFields()),
      field("search", &T::search, trackerSearchFields()),
      field("refresh", &T::refresh, refreshFields()),
      field("roll", &T::roll, rollFields()),
      field("scale", &T::scale, scaleFields()),
      field("foveal", &T::foveal, fovealFields()),
      field("loss", &T::loss, lossFields()),
  };
  return table;
}

void read(const Node& n, TrackerOptions& o) {
  trackerFields().read(n, o);
}
void write(YAML::Emitter& out, const TrackerOptions& o) {
  trackerFields().write(out, o);
}

TrackerOptions loadTrackerOptions(const std::filesystem::path& file) {
  const Node root = loadFile(file);
  TrackerOptions o;
  if (root.isMap() && root.has("track")) {
    read(root.child("track"), o);
  } else {
    read(root, o);
  }
  return o;
}

}  // namespace vsr::config
