// SPDX-License-Identifier: GPL-2.0-or-later
#include "vsrover/stereo/stereo_yaml.h"

#include "vsrover/config/correlator_yaml.h"

namespace vsr::config {
namespace {

using R = RangeCorrelatorOptions;

constexpr auto kModelByName = byName(parseRangeModelKind, rangeModelName);

const Fields<RangeFitOptions>& fitFields() {
  static const Fields<RangeFitOptions> table{
      field("loss", &RangeFitOptions::loss, byName(parseRobustLoss, robustLossName)),
      field("loss_scale", &RangeFitOptions::lossScale),
      field("extrapolation_margin", &RangeFitOptions::extrapolationMargin),
      field("distant_range", &RangeFitOptions::distantRange),
      field("leave_one_out", &RangeFitOptions::leaveOneOut),
      field("constrain_monotonic", &RangeFitOptions::constrainMonotonic),
  };
  return table;
}

const Fields<RollOptions>& rollFields() {
  static const Fields<RollOptions> table{
      field("estimate", &RollOptions::estimate),
      field("fixed_deg", &RollOptions::fixedDeg),
      field("range_deg", &RollOptions::rangeDeg),
      field("step_deg", &RollOptions::stepDeg),
      field("fit_window_deg", &RollOptions::fitWindowDeg),
      field("full_resolution", &RollOptions::fullResolution),
      field("template", &RollOptions::templateSize),
  };
  return table;
}

const Fields<CalibrationOptions>& calibrationFields() {
  static const Fields<CalibrationOptions> table{
      field("correlator", &CalibrationOptions::correlator, rangeCorrelatorFields()),
      field("fit", &CalibrationOptions::fit, fitFields()),
      field("roll", &CalibrationOptions::roll, rollFields()),
      field("models", &CalibrationOptions::models, listOf(kModelByName)),
      field("preferred", &CalibrationOptions::preferred, kModelByName),
      field("recommended_targets", &CalibrationOptions::recommendedTargets),
  };
  return table;
}

}  // namespace

const Fields<RangeCorrelatorOptions>& rangeCorrelatorFields() {
  static const Fields<R> table{
      field("front_end", &R::frontEnd, frontEndFields()),
      field("template", &R::templateSize),
      field("min_disparity", &R::minDisparity),
      field("max_disparity", &R::maxDisparity),
      field("vertical_tolerance", &R::verticalTolerance),
      field("min_score", &R::minScore),
      field("min_margin", &R::minMargin),
      field("require_texture", &R::requireTexture),
      field("texture", &R::texture, Flow{textureFields()}),
      field("subpixel", &R::subpixel, subpixelByName),
      field("roll_deg", &R::rollDeg),
  };
  return table;
}

void read(const Node& n, RangeCorrelatorOptions& o) {
  rangeCorrelatorFields().read(n, o);
}
void read(const Node& n, RangeFitOptions& o) {
  fitFields().read(n, o);
}
void read(const Node& n, RollOptions& o) {
  rollFields().read(n, o);
}
void read(const Node& n, CalibrationOptions& o) {
  calibrationFields().read(n, o);
}
void write(YAML::Emitter& out, const RangeCorrelatorOptions& o) {
  rangeCorrelatorFields().write(out, o);
}

}  // namespace vsr::config
