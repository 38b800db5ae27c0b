// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// YAML mapping of TrackerOptions (through vsrover/config).
///
/// Every key is optional; a missing key keeps the value of the preset (`preset: paper` or
/// `preset: default`, the default). Unknown keys are errors.
/// \code{.yaml}
///   preset: default              # or paper (the 1997 tracker)
///   front_end: {subsample: [128, 120], dog: [10, 14], weak_threshold: 1.0}
///   template_size: [32, 32]
///   texture: {min_strong_fraction: 0.5, min_sign_balance: 0.3}
///   subpixel: equiangular
///   accept: {min_score: 0.65, weak_score: 0.72, max_ratio: 0.93, reacquire_score: 0.76,
///            max_jump: 0, prefer_near_margin: 0.03}
///   search: {predict: true, velocity_smoothing: 0.7, radius: 6, grow_per_miss: 4,
///            whole_image_fallback: true, bank_decay: 0.9}
///   refresh: {policy: adaptive, every_n: 5, score_decay: 0.85, scale_change: 0.10,
///             roll_change_deg: 4, anchored: true, anchor_min_score: 0.70, anchor_max_shift: 2,
///             anchor_weight: 0.6, anchor_min_strong_fraction: 0.3}
///   roll: {enabled: true, range_deg: 10, step_deg: 5}
///   scale: {enabled: true, step: 1.06, min_scale: 0.5, max_scale: 16}
///   foveal: {enabled: true, template_size: [32, 32], dog: [6, 10], weak_threshold: 1.5,
///            min_strong_fraction: 0.35,
///            radius: 5, max_disagreement: 1.5, anchor_max_scale: 2, follow_scale: true}
///   loss: {loss_count: 3, pattern: {step: 0.5, rings: 3, dwell_cycles: 4}}
/// \endcode
#pragma once

#include <yaml-cpp/yaml.h>

#include "vsrover/config/fields.h"
#include "vsrover/config/yaml.h"
#include "vsrover/track/tracker_options.h"

namespace vsr::config {

/// The field table (vsrover/config/fields.h), for tables that nest the tracker's options.
const Fields<TrackerOptions>& trackerFields();

/// Reads \p n onto \p o. A `preset` key first replaces \p o by that preset; the other keys then
/// override its fields. Validates the result. \throws vsr::ConfigError naming file, line and field.
void read(const Node& n, TrackerOptions& o);

/// Loads a tracker configuration file (its root map, or its `track` section when the root has
/// one). \throws vsr::IoError, vsr::ConfigError.
TrackerOptions loadTrackerOptions(const std::filesystem::path& file);

/// Writes every field of \p o as a YAML map that read() accepts.
void write(YAML::Emitter& out, const TrackerOptions& o);

}  // namespace vsr::config
