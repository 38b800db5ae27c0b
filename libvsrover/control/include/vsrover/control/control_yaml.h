// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// YAML mapping of the controller's options (the config layer's conventions: a missing key
/// keeps the preset's value, unknown keys and bad values are vsr::ConfigError naming the file,
/// line and field).
///
/// \code{.yaml}
///   preset: default                # or paper (the 1997 controller); applied first
///   period: 0.1                    # s per control cycle
///   motion_hints: true
///   roll_from_attitude: true
///   scale_from_range: true
///   scale_hint_max_rel_sigma: 0.02
///   feed_forward_lead: 1.0
///   max_dropped_frames: 3
///   grab_timeout: 1.0
///   track: {...}                   # vsrover/track/tracker_yaml.h (its own preset key too)
///   range: {...}                   # the `correlator` map of vsrover/stereo/stereo_yaml.h
///   gaze: {lambda_near: 4, lambda_far: 2, lambda_slope: 30, deadband_px: 1.5, max_rate: 0.5,
///          offset: [0, 0], feed_forward: true, feed_forward_attitude: true, default_depth: 10}
///   drive: {pan_offset_deg: 0, bearing_from_body_centre: true, steer_gain: 0.8, turn_in_place_deg:
///   25, turn_in_place_rate: 0.15,
///           bands: [{min_range: 6, speed: 0.08, max_turn_rate: 0.2},
///                   {min_range: 3.5, speed: 0.06, max_turn_rate: 0.15},
///                   {min_range: 0, speed: 0.04, max_turn_rate: 0.1}],
///           no_range_speed: 0.04, stop_distance: 2.0, stop_sigmas: 1.0, stop_margin: 0.03,
///           tilt_cue: {enabled: true, tolerance: 0.3, min_drop: 0.25, learn_rate: 0.3,
///                      learn_above: 1.3},
///           range_period: 0.5, range_median: 3, predict_range: true, weak_speed_factor: 0.5}
///   supervisor: {fixate_tolerance_px: 5, fixate_cycles: 3, fixate_timeout: 30,
///                auto_approach: true, search_timeout: 90, max_losses: 20, max_time: 3600}
///   limits: {max_speed: 0.09, max_turn_rate: 0.25, max_accel: 0.1, max_turn_accel: 0.5,
///            max_head_rate: 1.0, max_head_accel: 8.0}
///   head: {mast: [0, 0.3, 1.3], camera: [0.05, 0.125, 0]}   # forward, left, up (m)
/// \endcode
#pragma once

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "vsrover/config/fields.h"
#include "vsrover/config/yaml.h"
#include "vsrover/control/servo.h"

namespace vsr::config {

/// The field table (vsrover/config/fields.h), for tables that nest the controller's options.
const Fields<control::ServoOptions>& servoFields();

/// Override the fields present in map \p n, then validate.
void read(const Node& n, control::GazeOptions& o);
void read(const Node& n, control::DriveLawOptions& o);
void read(const Node& n, control::SupervisorOptions& o);
void read(const Node& n, control::CommandLimits& o);
void read(const Node& n, control::HeadGeometry& o);
/// A `preset` key first replaces \p o by that preset.
void read(const Node& n, control::ServoOptions& o);

/// Loads a controller configuration file (its root map, or its `control` section when the root
/// has one). \throws vsr::IoError, vsr::ConfigError.
control::ServoOptions loadServoOptions(const std::filesystem::path& file);

/// Writes every field of \p o as a YAML map that read() accepts (the resolved options of a run).
void write(YAML::Emitter& out, const control::ServoOptions& o);

}  // namespace vsr::config
