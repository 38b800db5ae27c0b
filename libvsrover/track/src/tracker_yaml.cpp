// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/track/tracker_yaml.h"

#include <string>
#include <vector>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"

namespace vsr::config {
namespace {

template <class F>
void validated(const Node& n, F&& validate) {
  try {
    validate();
  } catch (const InvalidArgument& e) {
    throw ConfigError(n.where() + ": in '" + (n.path().empty() ? "<root>" : n.path()) +
                      "': " + e.what());
  }
}

void readSize(const Node& n, const char* key, Size& s) {
  if (!n.has(key)) return;
  const Node c = n.child(key);
  const std::vector<int> v = c.as<std::vector<int>>();
  if (v.size() != 2) c.fail("must be [width, height]");
  s = Size{v[0], v[1]};
}

void readDog(const Node& n, const char* key, DogOptions& d) {
  if (!n.has(key)) return;
  const Node c = n.child(key);
  const std::vector<int> v = c.as<std::vector<int>>();
  if (v.size() != 2) c.fail("must be [inner, outer]");
  d = DogOptions{v[0], v[1]};
}

void writeSize(YAML::Emitter& out, const char* key, Size s) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << s.width << s.height
      << YAML::EndSeq;
}

}  // namespace

void read(const Node& n, TrackerOptions& o) {
  if (n.isNull()) return;
  n.allowOnly({"preset", "front_end", "template_size", "texture", "subpixel", "accept", "search",
               "refresh", "roll", "scale", "foveal", "loss"});
  if (n.has("preset")) {
    const Node p = n.child("preset");
    validated(p, [&] { o = TrackerOptions::preset(p.as<std::string>()); });
  }
  if (n.has("front_end")) read(n.child("front_end"), o.frontEnd);
  readSize(n, "template_size", o.templateSize);
  if (n.has("texture")) read(n.child("texture"), o.texture);
  if (n.has("subpixel")) {
    const Node s = n.child("subpixel");
    validated(s, [&] { o.subpixel = parseSubpixelMethod(s.as<std::string>()); });
  }
  if (n.has("accept")) {
    const Node a = n.child("accept");
    a.allowOnly({"min_score", "weak_score", "max_ratio", "reacquire_score", "max_jump",
                 "prefer_near_margin"});
    a.read("min_score", o.accept.minScore);
    a.read("weak_score", o.accept.weakScore);
    a.read("max_ratio", o.accept.maxRatio);
    a.read("reacquire_score", o.accept.reacquireScore);
    a.read("max_jump", o.accept.maxJump);
    a.read("prefer_near_margin", o.accept.preferNearMargin);
    validated(a, [&] { o.accept.validate(); });
  }
  if (n.has("search")) {
    const Node s = n.child("search");
    s.allowOnly({"predict", "velocity_smoothing", "radius", "grow_per_miss", "whole_image_fallback",
                 "bank_decay"});
    s.read("predict", o.search.predict);
    s.read("velocity_smoothing", o.search.velocitySmoothing);
    s.read("radius", o.search.radius);
    s.read("grow_per_miss", o.search.growPerMiss);
    s.read("whole_image_fallback", o.search.wholeImageFallback);
    s.read("bank_decay", o.search.bankDecay);
    validated(s, [&] { o.search.validate(); });
  }
  if (n.has("refresh")) {
    const Node r = n.child("refresh");
    r.allowOnly({"policy", "every_n", "score_decay", "scale_change", "roll_change_deg", "anchored",
                 "anchor_min_score", "anchor_max_shift", "anchor_weight",
                 "anchor_min_strong_fraction"});
    if (r.has("policy")) {
      const Node p = r.child("policy");
      validated(p, [&] { o.refresh.policy = parseRefreshPolicy(p.as<std::string>()); });
    }
    r.read("every_n", o.refresh.everyN);
    r.read("score_decay", o.refresh.scoreDecay);
    r.read("scale_change", o.refresh.scaleChange);
    r.read("roll_change_deg", o.refresh.rollChangeDeg);
    r.read("anchored", o.refresh.anchored);
    r.read("anchor_min_score", o.refresh.anchorMinScore);
    r.read("anchor_max_shift", o.refresh.anchorMaxShift);
    r.read("anchor_weight", o.refresh.anchorWeight);
    r.read("anchor_min_strong_fraction", o.refresh.anchorMinStrongFraction);
    validated(r, [&] { o.refresh.validate(); });
  }
  if (n.has("roll")) {
    const Node r = n.child("roll");
    r.allowOnly({"enabled", "range_deg", "step_deg"});
    r.read("enabled", o.roll.enabled);
    r.read("range_deg", o.roll.rangeDeg);
    r.read("step_deg", o.roll.stepDeg);
    validated(r, [&] { o.roll.validate(); });
  }
  if (n.has("scale")) {
    const Node s = n.child("scale");
    s.allowOnly({"enabled", "step", "min_scale", "max_scale"});
    s.read("enabled", o.scale.enabled);
    s.read("step", o.scale.step);
    s.read("min_scale", o.scale.minScale);
    s.read("max_scale", o.scale.maxScale);
    validated(s, [&] { o.scale.validate(); });
  }
  if (n.has("foveal")) {
    const Node f = n.child("foveal");
    f.allowOnly({"enabled", "template_size", "dog", "weak_threshold", "min_strong_fraction",
                 "radius", "max_disagreement", "anchor_max_scale", "follow_scale"});
    f.read("enabled", o.foveal.enabled);
    readSize(f, "template_size", o.foveal.templateSize);
    readDog(f, "dog", o.foveal.dog);
    f.read("weak_threshold", o.foveal.weakThreshold);
    f.read("min_strong_fraction", o.foveal.minStrongFraction);
    f.read("radius", o.foveal.radius);
    f.read("max_disagreement", o.foveal.maxDisagreement);
    f.read("anchor_max_scale", o.foveal.anchorMaxScale);
    f.read("follow_scale", o.foveal.followScale);
    validated(f, [&] { o.foveal.validate(); });
  }
  if (n.has("loss")) {
    const Node l = n.child("loss");
    l.allowOnly({"loss_count", "pattern"});
    l.read("loss_count", o.loss.lossCount);
    if (l.has("pattern")) {
      const Node p = l.child("pattern");
      p.allowOnly({"step", "rings", "dwell_cycles"});
      p.read("step", o.loss.pattern.step);
      p.read("rings", o.loss.pattern.rings);
      p.read("dwell_cycles", o.loss.pattern.dwellCycles);
    }
    validated(l, [&] { o.loss.validate(); });
  }
  validated(n, [&] { o.validate(); });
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

void write(YAML::Emitter& out, const TrackerOptions& o) {
  out << YAML::BeginMap;
  out << YAML::Key << "front_end" << YAML::Value;
  write(out, o.frontEnd);
  writeSize(out, "template_size", o.templateSize);
  out << YAML::Key << "texture" << YAML::Value << YAML::BeginMap << YAML::Key
      << "min_strong_fraction" << YAML::Value << o.texture.minStrongFraction << YAML::Key
      << "min_sign_balance" << YAML::Value << o.texture.minSignBalance << YAML::EndMap;
  out << YAML::Key << "subpixel" << YAML::Value << subpixelMethodName(o.subpixel);
  out << YAML::Key << "accept" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min_score" << YAML::Value << o.accept.minScore;
  out << YAML::Key << "weak_score" << YAML::Value << o.accept.weakScore;
  out << YAML::Key << "max_ratio" << YAML::Value << o.accept.maxRatio;
  out << YAML::Key << "reacquire_score" << YAML::Value << o.accept.reacquireScore;
  out << YAML::Key << "max_jump" << YAML::Value << o.accept.maxJump;
  out << YAML::Key << "prefer_near_margin" << YAML::Value << o.accept.preferNearMargin;
  out << YAML::EndMap;
  out << YAML::Key << "search" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "predict" << YAML::Value << o.search.predict;
  out << YAML::Key << "velocity_smoothing" << YAML::Value << o.search.velocitySmoothing;
  out << YAML::Key << "radius" << YAML::Value << o.search.radius;
  out << YAML::Key << "grow_per_miss" << YAML::Value << o.search.growPerMiss;
  out << YAML::Key << "whole_image_fallback" << YAML::Value << o.search.wholeImageFallback;
  out << YAML::Key << "bank_decay" << YAML::Value << o.search.bankDecay;
  out << YAML::EndMap;
  out << YAML::Key << "refresh" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "policy" << YAML::Value << refreshPolicyName(o.refresh.policy);
  out << YAML::Key << "every_n" << YAML::Value << o.refresh.everyN;
  out << YAML::Key << "score_decay" << YAML::Value << o.refresh.scoreDecay;
  out << YAML::Key << "scale_change" << YAML::Value << o.refresh.scaleChange;
  out << YAML::Key << "roll_change_deg" << YAML::Value << o.refresh.rollChangeDeg;
  out << YAML::Key << "anchored" << YAML::Value << o.refresh.anchored;
  out << YAML::Key << "anchor_min_score" << YAML::Value << o.refresh.anchorMinScore;
  out << YAML::Key << "anchor_max_shift" << YAML::Value << o.refresh.anchorMaxShift;
  out << YAML::Key << "anchor_weight" << YAML::Value << o.refresh.anchorWeight;
  out << YAML::Key << "anchor_min_strong_fraction" << YAML::Value
      << o.refresh.anchorMinStrongFraction;
  out << YAML::EndMap;
  out << YAML::Key << "roll" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << o.roll.enabled;
  out << YAML::Key << "range_deg" << YAML::Value << o.roll.rangeDeg;
  out << YAML::Key << "step_deg" << YAML::Value << o.roll.stepDeg;
  out << YAML::EndMap;
  out << YAML::Key << "scale" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << o.scale.enabled;
  out << YAML::Key << "step" << YAML::Value << o.scale.step;
  out << YAML::Key << "min_scale" << YAML::Value << o.scale.minScale;
  out << YAML::Key << "max_scale" << YAML::Value << o.scale.maxScale;
  out << YAML::EndMap;
  out << YAML::Key << "foveal" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << o.foveal.enabled;
  writeSize(out, "template_size", o.foveal.templateSize);
  out << YAML::Key << "dog" << YAML::Value << YAML::Flow << YAML::BeginSeq << o.foveal.dog.inner
      << o.foveal.dog.outer << YAML::EndSeq;
  out << YAML::Key << "weak_threshold" << YAML::Value << o.foveal.weakThreshold;
  out << YAML::Key << "min_strong_fraction" << YAML::Value << o.foveal.minStrongFraction;
  out << YAML::Key << "radius" << YAML::Value << o.foveal.radius;
  out << YAML::Key << "max_disagreement" << YAML::Value << o.foveal.maxDisagreement;
  out << YAML::Key << "anchor_max_scale" << YAML::Value << o.foveal.anchorMaxScale;
  out << YAML::Key << "follow_scale" << YAML::Value << o.foveal.followScale;
  out << YAML::EndMap;
  out << YAML::Key << "loss" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "loss_count" << YAML::Value << o.loss.lossCount;
  out << YAML::Key << "pattern" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "step" << YAML::Value << o.loss.pattern.step;
  out << YAML::Key << "rings" << YAML::Value << o.loss.pattern.rings;
  out << YAML::Key << "dwell_cycles" << YAML::Value << o.loss.pattern.dwellCycles;
  out << YAML::EndMap << YAML::EndMap;
  out << YAML::EndMap;
}

}  // namespace vsr::config
