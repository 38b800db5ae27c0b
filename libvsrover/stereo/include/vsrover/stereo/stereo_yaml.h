// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// YAML mapping of the stereo options (the config layer's conventions: fields left out keep
/// their defaults, unknown fields and bad values are vsr::ConfigError naming file, line, field).
///
/// \code{.yaml}
///   correlator:
///     front_end: {subsample: [128, 120], dog: [10, 14]}   # config::read(FrontEndOptions)
///     template: [32, 32]
///     min_disparity: -8          # full-resolution pixels
///     max_disparity: 256
///     vertical_tolerance: 8      # full-resolution rows
///     min_score: 0.6
///     min_margin: 0.02
///     require_texture: true
///     texture: {min_strong_fraction: 0.5, min_sign_balance: 0.3}
///     subpixel: equiangular
///     roll_deg: 0.0
///   fit: {loss: none, loss_scale: 0, extrapolation_margin: 0.1, distant_range: 50,
///         leave_one_out: true, constrain_monotonic: true}
///   roll: {estimate: true, fixed_deg: 0, range_deg: 3, step_deg: 0.1, fit_window_deg: 0.6,
///          full_resolution: true, template: [160, 160]}
///   models: [inverse, poly4]
///   preferred: inverse
///   recommended_targets: 12
/// \endcode
#pragma once

#include <yaml-cpp/yaml.h>

#include "vsrover/config/fields.h"
#include "vsrover/config/yaml.h"
#include "vsrover/stereo/calibrate.h"

namespace vsr::config {

/// The field table of the `correlator` map (vsrover/config/fields.h), for tables that nest it.
const Fields<RangeCorrelatorOptions>& rangeCorrelatorFields();

/// Overrides the fields of \p o present in map \p n, then validates.
void read(const Node& n, RangeCorrelatorOptions& o);
void read(const Node& n, RangeFitOptions& o);
void read(const Node& n, RollOptions& o);
/// Keys: correlator, fit, roll, models, preferred, recommended_targets.
void read(const Node& n, CalibrationOptions& o);

/// Writes \p o as a YAML map that read() accepts.
void write(YAML::Emitter& out, const RangeCorrelatorOptions& o);

}  // namespace vsr::config
