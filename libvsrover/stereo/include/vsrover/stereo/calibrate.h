// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The twelve-target calibration procedure (what vsr-calibrate runs): load each target's stereo
/// pair, estimate the relative roll on the distant targets, measure every target's disparity
/// with the roll taken out, check the targets, fit the range models with Ceres and report.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "vsrover/stereo/calibration.h"
#include "vsrover/stereo/capture_set.h"
#include "vsrover/stereo/range_correlator.h"
#include "vsrover/stereo/range_fit.h"
#include "vsrover/stereo/roll.h"

namespace vsr {

/// Options of calibrate().
struct CalibrationOptions {
  /// Correlator settings to calibrate for (their front end and template size are recorded in
  /// the file; rollDeg is replaced by the estimate).
  RangeCorrelatorOptions correlator;
  /// Models to fit (non-empty, no repeats). Default both.
  std::vector<RangeModelKind> models{RangeModelKind::kInverse, RangeModelKind::kPoly4};
  /// Model written as preferred; must be among models. Default inverse.
  RangeModelKind preferred = RangeModelKind::kInverse;
  RangeFitOptions fit;  ///< Fit options (robust loss, extrapolation margin, distant range).
  RollOptions roll;     ///< Roll search.
  /// A warning is given below this many targets (the paper's procedure uses 12). Default 12.
  int recommendedTargets = 12;

  /// Throws vsr::InvalidArgument naming the bad field.
  void validate() const;
};

/// A target as measured.
struct TargetMeasurement {
  std::string name;
  double distance = 0.0;  ///< Metres (inf for distant).
  bool distant = false;
  Point2d pixel;            ///< Point measured (the manifest's, or the region's most textured).
  bool fromRegion = false;  ///< The point was chosen in a region.
  DisparityMeasurement measurement;
};

/// Everything calibrate() found.
struct CalibrationResult {
  StereoCalibration calibration;
  RollEstimate roll;
  std::vector<TargetMeasurement> targets;  ///< In manifest order.
  std::vector<RangeFit> fits;              ///< One per model, in options order.
  std::vector<std::string> warnings;

  /// The per-model summary (model, roll, RMS / max / leave-one-out errors).
  [[nodiscard]] std::string briefReport() const;
  /// The full text report: per target disparity, score, measured vs fitted range and
  /// residual for each model; then per model RMS, max and leave-one-out errors.
  [[nodiscard]] std::string fullReport() const;
  /// The report as YAML (stored in the calibration file).
  [[nodiscard]] std::string reportYaml() const;
};

/// Progress callback: (done, total, what).
using CalibrationProgress = std::function<void(int, int, const std::string&)>;

/// Runs the calibration on \p set.
/// \throws vsr::IoError (unreadable image), vsr::SizeError (image size differs from the
///         manifest's), vsr::InvalidArgument (a target whose disparity cannot be measured,
///         too few targets, duplicate distances, disparities not decreasing with distance,
///         non-monotonic fit), each naming the target or file.
CalibrationResult calibrate(const CaptureSet& set, const CalibrationOptions& options = {},
                            const CalibrationProgress& progress = {});

}  // namespace vsr
