// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/stereo_yaml.h"

#include <string>
#include <vector>

#include "vsrover/config/correlator_yaml.h"
#include "vsrover/core/error.h"

namespace vsr::config {
namespace {

Size readSize(const Node& n) {
  const std::vector<int> v = n.as<std::vector<int>>();
  if (v.size() != 2) n.fail("must be [width, height]");
  return Size{v[0], v[1]};
}

template <class F>
void validated(const Node& n, F&& validate) {
  try {
    validate();
  } catch (const InvalidArgument& e) {
    throw ConfigError(n.where() + ": in '" + (n.path().empty() ? "<root>" : n.path()) +
                      "': " + e.what());
  }
}

}  // namespace

void read(const Node& n, RangeCorrelatorOptions& o) {
  n.allowOnly({"front_end", "template", "min_disparity", "max_disparity", "vertical_tolerance",
               "min_score", "min_margin", "require_texture", "texture", "subpixel", "roll_deg"});
  if (n.has("front_end")) read(n.child("front_end"), o.frontEnd);
  if (n.has("template")) o.templateSize = readSize(n.child("template"));
  n.read("min_disparity", o.minDisparity);
  n.read("max_disparity", o.maxDisparity);
  n.read("vertical_tolerance", o.verticalTolerance);
  n.read("min_score", o.minScore);
  n.read("min_margin", o.minMargin);
  n.read("require_texture", o.requireTexture);
  if (n.has("texture")) read(n.child("texture"), o.texture);
  if (n.has("subpixel")) {
    const Node s = n.child("subpixel");
    validated(s, [&] { o.subpixel = parseSubpixelMethod(s.as<std::string>()); });
  }
  n.read("roll_deg", o.rollDeg);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, RangeFitOptions& o) {
  n.allowOnly({"loss", "loss_scale", "extrapolation_margin", "distant_range", "leave_one_out",
               "constrain_monotonic"});
  if (n.has("loss")) {
    const Node l = n.child("loss");
    validated(l, [&] { o.loss = parseRobustLoss(l.as<std::string>()); });
  }
  n.read("loss_scale", o.lossScale);
  n.read("extrapolation_margin", o.extrapolationMargin);
  n.read("distant_range", o.distantRange);
  n.read("leave_one_out", o.leaveOneOut);
  n.read("constrain_monotonic", o.constrainMonotonic);
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, RollOptions& o) {
  n.allowOnly({"estimate", "fixed_deg", "range_deg", "step_deg", "fit_window_deg",
               "full_resolution", "template"});
  n.read("estimate", o.estimate);
  n.read("fixed_deg", o.fixedDeg);
  n.read("range_deg", o.rangeDeg);
  n.read("step_deg", o.stepDeg);
  n.read("fit_window_deg", o.fitWindowDeg);
  n.read("full_resolution", o.fullResolution);
  if (n.has("template")) o.templateSize = readSize(n.child("template"));
  validated(n, [&] { o.validate(); });
}

void read(const Node& n, CalibrationOptions& o) {
  n.allowOnly({"correlator", "fit", "roll", "models", "preferred", "recommended_targets"});
  if (n.has("correlator")) read(n.child("correlator"), o.correlator);
  if (n.has("fit")) read(n.child("fit"), o.fit);
  if (n.has("roll")) read(n.child("roll"), o.roll);
  if (n.has("models")) {
    const Node m = n.child("models");
    o.models.clear();
    for (const Node& e : m.elements()) {
      validated(e, [&] { o.models.push_back(parseRangeModelKind(e.as<std::string>())); });
    }
  }
  if (n.has("preferred")) {
    const Node p = n.child("preferred");
    validated(p, [&] { o.preferred = parseRangeModelKind(p.as<std::string>()); });
  }
  n.read("recommended_targets", o.recommendedTargets);
  validated(n, [&] { o.validate(); });
}

}  // namespace vsr::config
