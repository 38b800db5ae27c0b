// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/tracker_yaml.h"

#include "vsrover/config/correlator_yaml.h"

namespace vsr::config {

// Each section's table is written where the section is, as in the YAML document.
const Fields<TrackerOptions>& trackerFields() {
  using T = TrackerOptions;
  using Accept = T::Accept;
  using Search = T::Search;
  using Refresh = T::Refresh;
  using Roll = T::Roll;
  using Scale = T::Scale;
  using Foveal = T::Foveal;
  using Loss = T::Loss;
  using Pattern = SearchPatternOptions;
  static const Fields<T> table{
      preset<T>(),
      field("front_end", &T::frontEnd, frontEndFields()),
      field("template_size", &T::templateSize),
      field("texture", &T::texture, textureFields()),
      field("subpixel", &T::subpixel, subpixelByName),
      field("accept", &T::accept,
            Fields<Accept>{
                field("min_score", &Accept::minScore),
                field("weak_score", &Accept::weakScore),
                field("max_ratio", &Accept::maxRatio),
                field("reacquire_score", &Accept::reacquireScore),
                field("max_jump", &Accept::maxJump),
                field("prefer_near_margin", &Accept::preferNearMargin),
            }),
      field("search", &T::search,
            Fields<Search>{
                field("predict", &Search::predict),
                field("velocity_smoothing", &Search::velocitySmoothing),
                field("radius", &Search::radius),
                field("grow_per_miss", &Search::growPerMiss),
                field("whole_image_fallback", &Search::wholeImageFallback),
                field("bank_decay", &Search::bankDecay),
            }),
      field("refresh", &T::refresh,
            Fields<Refresh>{
                field("policy", &Refresh::policy, byName(parseRefreshPolicy, refreshPolicyName)),
                field("every_n", &Refresh::everyN),
                field("score_decay", &Refresh::scoreDecay),
                field("scale_change", &Refresh::scaleChange),
                field("roll_change_deg", &Refresh::rollChangeDeg),
                field("anchored", &Refresh::anchored),
                field("anchor_min_score", &Refresh::anchorMinScore),
                field("anchor_max_shift", &Refresh::anchorMaxShift),
                field("anchor_weight", &Refresh::anchorWeight),
                field("anchor_min_strong_fraction", &Refresh::anchorMinStrongFraction),
            }),
      field("roll", &T::roll,
            Fields<Roll>{
                field("enabled", &Roll::enabled),
                field("range_deg", &Roll::rangeDeg),
                field("step_deg", &Roll::stepDeg),
            }),
      field("scale", &T::scale,
            Fields<Scale>{
                field("enabled", &Scale::enabled),
                field("step", &Scale::step),
                field("min_scale", &Scale::minScale),
                field("max_scale", &Scale::maxScale),
            }),
      field("foveal", &T::foveal,
            Fields<Foveal>{
                field("enabled", &Foveal::enabled),
                field("template_size", &Foveal::templateSize),
                field("dog", &Foveal::dog, DogCodec{}),
                field("weak_threshold", &Foveal::weakThreshold),
                field("min_strong_fraction", &Foveal::minStrongFraction),
                field("radius", &Foveal::radius),
                field("max_disagreement", &Foveal::maxDisagreement),
                field("anchor_max_scale", &Foveal::anchorMaxScale),
                field("follow_scale", &Foveal::followScale),
            }),
      field("loss", &T::loss,
            Fields<Loss>{
                field("loss_count", &Loss::lossCount),
                field("pattern", &Loss::pattern,
                      Fields<Pattern>{
                          field("step", &Pattern::step),
                          field("rings", &Pattern::rings),
                          field("dwell_cycles", &Pattern::dwellCycles),
                      }),
            }),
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
