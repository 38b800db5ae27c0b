// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The stereo calibration file: range model(s), relative roll, the settings the calibration was
/// made under and its fit report, as versioned YAML (docs/calibration.md describes every field).
///
/// A disparity depends on the image size, the subsampling, the DoG windows and the template
/// size, so a calibration is only valid under the same settings: checkSettings() (and
/// apply()) refuse a file made under other settings instead of giving a silently wrong range.
///
/// \code
///   vsr::StereoCalibration cal = vsr::StereoCalibration::load("calib.yaml");
///   vsr::RangeCorrelatorOptions o;               // settings in use
///   cal.apply(o, {640, 480});                    // checks them, sets the roll
///   vsr::RangeCorrelator rc(o);
///   vsr::DisparityMeasurement m = rc.measure(vsr::view(l), vsr::view(r), {320, 240});
///   vsr::RangeEstimate z = cal.range(m.disparity);
/// \endcode
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vsrover/core/geometry.h"
#include "vsrover/signal/dog.h"
#include "vsrover/stereo/range_correlator.h"
#include "vsrover/stereo/range_model.h"

namespace vsr {

/// Format tag and version written into calibration files.
inline constexpr const char* kCalibrationFormat = "vsrover-stereo-calibration";
inline constexpr int kCalibrationVersion = 1;

/// The settings a disparity depends on.
struct CalibrationSettings {
  Size imageSize;                 ///< Camera image size (full resolution).
  std::optional<Size> subsample;  ///< Working size; std::nullopt = full resolution.
  DogOptions dog;                 ///< DoG windows (working pixels).
  Size templateSize;              ///< Template size (working pixels).

  /// The settings of correlator options \p o on images of \p imageSize.
  static CalibrationSettings of(const RangeCorrelatorOptions& o, Size imageSize);
  /// Human-readable, e.g. "640x480 images, subsample 128x120, DoG 10/14, template 32x32".
  [[nodiscard]] std::string describe() const;
  friend bool operator==(const CalibrationSettings&, const CalibrationSettings&) = default;
};

/// A stereo calibration.
struct StereoCalibration {
  CalibrationSettings settings;  ///< Settings the calibration was made under.
  double rollDeg = 0.0;  ///< Relative roll of the right camera (RangeCorrelatorOptions::rollDeg).
  std::optional<RangeModel> inverse;                    ///< Inverse model, if fitted.
  std::optional<RangeModel> poly4;                      ///< Polynomial model, if fitted.
  RangeModelKind preferred = RangeModelKind::kInverse;  ///< Model used by range().
  /// Informative: search band of the calibration (full-resolution pixels/rows).
  double minDisparity = 0.0, maxDisparity = 0.0, verticalTolerance = 0.0;
  std::string createdBy;   ///< Program and version that wrote it.
  std::string captureSet;  ///< Manifest the calibration was made from.
  /// Fit report as a YAML document (written and read back verbatim; informative).
  std::string reportYaml;

  /// The model of \p kind (default: preferred). \throws vsr::ConfigError when it is absent.
  [[nodiscard]] const RangeModel& model(std::optional<RangeModelKind> kind = std::nullopt) const;
  /// Range at disparity \p d with model \p kind (default: preferred).
  [[nodiscard]] RangeEstimate range(double d,
                                    std::optional<RangeModelKind> kind = std::nullopt) const;

  /// Throws vsr::ConfigError listing every setting that differs from \p inUse (e.g.
  /// "calib.yaml was made with subsample 128x120 but the correlator uses none").
  void checkSettings(const CalibrationSettings& inUse) const;
  /// checkSettings(CalibrationSettings::of(o, imageSize)), then sets o.rollDeg = rollDeg.
  void apply(RangeCorrelatorOptions& o, Size imageSize) const;

  /// Writes the file atomically (report::writeTextFile(): a temporary file renamed over it, so a
  /// failed write leaves the old file whole). \throws vsr::IoError when it cannot be written.
  void save(const std::filesystem::path& file) const;
  /// Reads a file written by save() (any older supported version).
  /// \throws vsr::IoError (unreadable), vsr::ConfigError (malformed, wrong format or version,
  ///         missing field, or a model that fails its checks: message names file and field).
  static StereoCalibration load(const std::filesystem::path& file);
  /// Same, from YAML text (\p source names it in messages).
  static StereoCalibration parse(const std::string& text, const std::string& source);
  /// The YAML text save() writes.
  [[nodiscard]] std::string toYaml() const;

  /// Where it was loaded from ("" when built in memory), for messages.
  std::string source;
};

}  // namespace vsr
